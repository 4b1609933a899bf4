// MAVLink parser over arbitrary bytes (fed in fuzzer-chosen chunk sizes), every verified frame
// decoded as its message, re-encoded and walked by the generic field visitor.
// Invariants: bytesReceived == bytesInFrames + bytesDiscarded + pendingBytes() after each feed; a
// frame's bytes are within the frame buffer; a decoded message encodes back to the received payload
// (zero-extended: v2 zero truncation).
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "fuzz_check.hpp"
#include "protocol/inspect.hpp"
#include "protocol/mavlink.hpp"
#include "protocol/parser.hpp"

using namespace imu::mavlink;

namespace {

void checkFrame(const Frame& f) {
    FUZZ_CHECK(f.rawLength <= kMaxFrameLength);
    FUZZ_CHECK(f.headerLength() + f.payloadLength + kChecksumLength <= f.rawLength);
    FUZZ_CHECK(f.version == 1 || f.version == 2);
    std::size_t fields = 0;
    const bool known = visitFrameFields(f, [&](const FieldValue& v) {
        ++fields;
        FUZZ_CHECK(!v.name.empty());
        FUZZ_CHECK(v.text.size() <= kMaxPayloadLength);
        if (v.isInteger)
            FUZZ_CHECK(v.isSigned ? double(v.integer) == v.number
                                  : double(v.unsignedInteger) == v.number);
    });
    FUZZ_CHECK(known == (f.verified() && !messageName(f.msgid).empty()));
    bool decoded = false;
    visitMessage(f, [&](const auto& msg) {
        using M = std::remove_cvref_t<decltype(msg)>;
        decoded = true;
        std::array<std::uint8_t, M::maxLength> again{};
        FUZZ_CHECK(msg.encode(again) == M::maxLength);
        const auto payload = f.payload();
        const std::size_t n = std::min<std::size_t>(payload.size(), M::maxLength);
        FUZZ_CHECK(std::memcmp(again.data(), payload.data(), n) == 0);
        for (std::size_t i = n; i < M::maxLength; ++i) FUZZ_CHECK(again[i] == 0);
    });
    FUZZ_CHECK(decoded == known);
    if (known) FUZZ_CHECK(fields > 0);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    Parser parser;
    std::size_t pos = 0;
    std::uint64_t frameBytes = 0;
    // The first byte picks the chunk sizes, so frames also arrive split across feeds.
    const std::size_t chunk = size > 0 ? 1 + data[0] % 64 : 1;
    while (pos < size) {
        const std::size_t n = std::min(chunk, size - pos);
        parser.feed(std::span<const std::uint8_t>(data + pos, n), [&](const Frame& f) {
            checkFrame(f);
            frameBytes += f.rawLength;
        });
        pos += n;
        const ParserStats& s = parser.stats();
        // The parser's own accounting rule (parser.hpp), after every feed.
        FUZZ_CHECK(s.bytesReceived == s.bytesInFrames + s.bytesDiscarded + parser.pendingBytes());
    }
    const ParserStats& s = parser.stats();
    FUZZ_CHECK(s.bytesReceived == size);
    FUZZ_CHECK(frameBytes >= s.bytesInFrames);  // frames may overlap, bytes count once
    FUZZ_CHECK(s.framesV1 <= s.framesOk && s.framesSigned <= s.framesOk);
    FUZZ_CHECK(parser.sources().size() <= Parser::kMaxSources);
    return 0;
}
