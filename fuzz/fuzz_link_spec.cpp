// The link-spec parser (core/link/link_spec) over arbitrary text. Invariants: a spec it accepts
// has a port in 1..65535 where one is used and a loss in 0..100, and its canonical text parses
// back to the same spec (the header's promise: parseLinkSpec(toString(s)) == s).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_check.hpp"
#include "link/link_spec.hpp"

using namespace imu::link;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const LinkSpecResult r = parseLinkSpec(text);
    if (!r) {
        FUZZ_CHECK(!r.error.empty());
        return 0;
    }
    const LinkSpec& s = *r.spec;
    if (s.kind == LinkKind::Tcp || s.kind == LinkKind::Udp)
        FUZZ_CHECK(s.port >= 1 && s.port <= 65535);
    if (s.kind == LinkKind::Serial) FUZZ_CHECK(s.autoBaud ? s.baud == 0 : s.baud > 0);
    FUZZ_CHECK(s.lossPercent >= 0 && s.lossPercent <= 100);
    const LinkSpecResult again = parseLinkSpec(toString(s));
    FUZZ_CHECK(again && *again.spec == s);
    return 0;
}
