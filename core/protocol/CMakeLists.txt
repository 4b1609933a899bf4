# The MAVLink codec is header-only (the firmware compiles the same headers): nothing to add to
# imucore. Users link imucore_headers and include "protocol/mavlink.hpp".
