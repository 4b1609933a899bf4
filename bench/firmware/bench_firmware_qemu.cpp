// bench_firmware_qemu [--seconds S] [--motion M] [--realtime]
// Runs the Cortex-M3 image on QEMU (scripts/firmware-qemu, -icount shift=0) and reads the
// firmware's own measurements from COM2 for S seconds of virtual time: NAMED_VALUE_INT EKF_INSN
// and CYC_INSN (instructions of the last EKF step and the last whole 100 Hz cycle, once a
// second), EKF_MAX / CYC_MAX (largest in each second), SYS_STATUS.load (per mille of a 72 MHz
// cycle) and STACK_MAX. Prints median / max of each. By default QEMU skips idle time
// (--fast); --realtime runs it at wall-clock speed.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "sitl_client.hpp"

using namespace imu;
using namespace std::chrono_literals;

namespace {

struct Series {
    std::vector<long> values;
    void add(long v) { values.push_back(v); }
    long median() const {
        if (values.empty()) return 0;
        std::vector<long> s = values;
        std::nth_element(s.begin(), s.begin() + static_cast<long>(s.size() / 2), s.end());
        return s[s.size() / 2];
    }
    long max() const {
        return values.empty() ? 0 : *std::max_element(values.begin(), values.end());
    }
};

}  // namespace

int main(int argc, char** argv) {
    double seconds = 60;
    std::string motion = "tumble";
    bool realtime = false;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--seconds" && i + 1 < argc)
            seconds = std::atof(argv[++i]);
        else if (a == "--motion" && i + 1 < argc)
            motion = argv[++i];
        else if (a == "--realtime")
            realtime = true;
        else {
            std::fprintf(stderr,
                         "usage: bench_firmware_qemu [--seconds S] [--motion M] [--realtime]\n");
            return 2;
        }
    }
    std::vector<std::string> args{
        "--tcp", "auto", "--no-pty", "--wait", "--elf", IMU_FIRMWARE_QEMU_ELF, "--motion", motion};
    if (!realtime) args.push_back("--fast");
    test::SitlProcess qemu(args);
    if (!qemu.started()) {
        std::fprintf(stderr, "bench_firmware_qemu: scripts/firmware-qemu did not start\n");
        return 1;
    }
    test::MavClient c = test::MavClient::tcp(qemu.tcpPort());
    if (!c.ok()) return 1;
    std::map<std::string, Series> named;
    Series load;
    std::string icount;
    std::uint32_t lastMs = 0;
    const auto wall = std::chrono::steady_clock::now();
    c.readUntil(std::chrono::milliseconds(static_cast<long>(seconds * 1000 * 5 + 10000)),
                [&](const mavlink::Frame& f) {
                    if (auto n = f.as<mavlink::msg::NamedValueInt>()) {
                        const std::string name(n->valueName.data(),
                                               strnlen(n->valueName.data(), n->valueName.size()));
                        if (n->timeBootMs >= 1000) named[name].add(n->value);  // skip the start
                        lastMs = std::max(lastMs, n->timeBootMs);
                    } else if (auto s = f.as<mavlink::msg::SysStatus>()) {
                        load.add(s->load);
                    } else if (auto t = f.as<mavlink::msg::Statustext>()) {
                        const std::string text(t->text.data(), strnlen(t->text.data(), 50));
                        if (text.rfind("icount check", 0) == 0) icount = text;
                    }
                    return lastMs >= seconds * 1000;
                });
    const double wallS =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count();
    qemu.stop();
    std::printf("QEMU mps2-an385 (Cortex-M3), -icount shift=0, %s, %.0f s virtual in %.1f s wall\n",
                motion.c_str(), lastMs / 1000.0, wallS);
    std::printf("%s (expect 100000..100400)\n", icount.c_str());
    std::printf("%-10s %10s %10s %8s\n", "", "median", "max", "samples");
    for (const char* k : {"EKF_INSN", "CYC_INSN", "EKF_MAX", "CYC_MAX", "STACK_MAX"}) {
        const Series& s = named[k];
        std::printf("%-10s %10ld %10ld %8zu\n", k, s.median(), s.max(), s.values.size());
    }
    std::printf("%-10s %10ld %10ld %8zu  (per mille of 10 ms at 72 MHz)\n", "load", load.median(),
                load.max(), load.values.size());
    std::printf(
        "budgets: EKF <= 60000, cycle <= 150000 instructions; the paper's dsPIC33F: "
        "400000 per cycle\n");
    std::printf("bad checksums %u\n", c.stats().badChecksums);
    return named["EKF_INSN"].values.empty() ? 1 : 0;
}
