#include "link/baud_probe.hpp"

#include <algorithm>
#include <array>

namespace imu::link {

BaudProbeResult probeBaud(Link& link, FrameValidator& validator, const BaudProbeOptions& options,
                          int preferred, const std::function<bool()>& cancelled) {
    using Clock = std::chrono::steady_clock;
    BaudProbeResult result;
    if (!link.supportsBaud()) {
        result.error = link.describe() + " has no baud rate to probe";
        return result;
    }
    std::vector<int> rates = options.rates;
    if (preferred != 0) {
        std::erase(rates, preferred);
        rates.insert(rates.begin(), preferred);
    }
    std::array<std::uint8_t, 1024> buffer{};
    for (const int rate : rates) {
        if (cancelled && cancelled()) {
            result.error = "baud probe cancelled";
            return result;
        }
        if (!link.setBaud(rate)) {
            result.error = link.lastError();
            if (link.state() != LinkState::Open) return result;
            continue;
        }
        validator.reset();
        BaudTrial trial{rate, 0, 0, {}};
        std::vector<std::uint8_t> received;
        const auto start = Clock::now();
        const auto deadline = start + options.timePerRate;
        while (Clock::now() < deadline && trial.goodFrames < options.framesToLock) {
            if (cancelled && cancelled()) break;
            const auto left =
                std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
            const auto n = link.read(buffer, std::clamp(left, std::chrono::milliseconds(1),
                                                        std::chrono::milliseconds(20)));
            if (n < 0) {
                result.error = link.lastError();
                result.trials.push_back(trial);
                return result;
            }
            const auto chunk = std::span<const std::uint8_t>(buffer.data(), std::size_t(n));
            trial.bytes += chunk.size();
            trial.goodFrames += validator.feed(chunk);
            received.insert(received.end(), chunk.begin(), chunk.end());
        }
        trial.elapsed = std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - start);
        result.trials.push_back(trial);
        if (trial.goodFrames >= options.framesToLock) {
            result.baud = rate;
            result.bytes = std::move(received);
            result.error.clear();
            return result;
        }
    }
    result.error = "no valid frames at any baud rate tried";
    return result;
}

}  // namespace imu::link
