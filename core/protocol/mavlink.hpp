#pragma once
// MAVLink v2 codec: message definitions, encoder, parser, generic field access.
#include "protocol/crc.hpp"
#include "protocol/encoder.hpp"
#include "protocol/enums.hpp"
#include "protocol/field.hpp"
#include "protocol/frame.hpp"
#include "protocol/inspect.hpp"
#include "protocol/parser.hpp"
#include "protocol/registry.hpp"
#include "protocol/text.hpp"
