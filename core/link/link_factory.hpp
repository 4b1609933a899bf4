#pragma once
#include <memory>

#include "link/link.hpp"
#include "link/link_spec.hpp"

namespace imu::link {

// The link a spec describes, not yet opened. A serial spec with autoBaud starts at 115200 until
// the probe (LinkRunnerOptions::autoBaud) picks the rate.
std::unique_ptr<Link> makeLink(const LinkSpec& spec);

}  // namespace imu::link
