// imustation-cli param list|get|set|save|load|diff SPEC ...: the device's parameters from a
// script, as MAVProxy's `param`. The link, the parameter client (PARAM_SET verified by its
// PARAM_VALUE echo) and the file format (QGroundControl's, as the GUI editor's) are core's.
#include <fnmatch.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "app/param_table.hpp"
#include "args.hpp"
#include "command.hpp"
#include "live_link.hpp"
#include "protocol/enums.hpp"
#include "vehicle/clock.hpp"
#include "vehicle/mavlink_calibration_transport.hpp"
#include "vehicle/param_compare.hpp"
#include "vehicle/param_file.hpp"

namespace {

using namespace imu::cli;
namespace veh = imu::vehicle;

const char* kUsage =
    "usage: imustation-cli param list SPEC\n"
    "       imustation-cli param get  SPEC NAME|PATTERN...\n"
    "       imustation-cli param set  SPEC NAME VALUE [NAME VALUE...] [--store]\n"
    "       imustation-cli param save SPEC FILE\n"
    "       imustation-cli param load SPEC FILE [--store]\n"
    "       imustation-cli param diff SPEC FILE\n"
    "       imustation-cli param info [NAME|PATTERN...]\n"
    "Reads and writes the parameters of a MAVLink device on a live link. The whole set is\n"
    "fetched first (PARAM_REQUEST_LIST, missing indices re-read); each PARAM_SET counts only\n"
    "when the device's PARAM_VALUE echo carries the new value.\n"
    "  SPEC        serial:/dev/ttyUSB0:auto | serial:/dev/ttyUSB0:921600 | tcp:HOST:PORT | ...\n"
    "  list        every parameter, NAME VALUE a line, by name\n"
    "  get         the named ones; a PATTERN may use * and ? ('MAG_*')\n"
    "  set         writes each NAME VALUE (all must be known to the device, or nothing is sent)\n"
    "  save FILE   the whole set, in the GUI editor's file layout ('-' = stdout)\n"
    "  load FILE   writes the values of FILE that differ from the device's (a file with a bad\n"
    "              line or a name the device does not have writes nothing)\n"
    "  diff FILE   the parameters whose device value differs from FILE's\n"
    "  info        the firmware's parameter table, no link needed: NAME TYPE UNIT MIN..MAX\n"
    "              DEFAULT and what it does, for all or the named ones\n"
    "  --store     then MAV_CMD_PREFLIGHT_STORAGE (write), confirmed by its COMMAND_ACK\n"
    "  --timeout S wait at most S seconds for the link and the parameter set (default 10)\n"
    "Exit codes: 0 done (diff: no difference); 1 the device refused a value (out of range or\n"
    "read-only) or the storage write, diff: differences found; 2 usage; 3 unreadable or\n"
    "malformed FILE; 4 no link, or no answer in time; 5 a parameter the device does not have.\n";

int fail(int code, const std::string& message) {
    return imu::cli::fail("param", code, message);
}

// The shortest text that reads back as the same float.
std::string formatValue(float v) {
    char buf[32];
    for (int precision = 1; precision <= 9; ++precision) {
        std::snprintf(buf, sizeof buf, "%.*g", precision, double(v));
        if (std::strtof(buf, nullptr) == v) break;
    }
    return buf;
}

bool parseValue(const std::string& text, float& out) {
    char* end = nullptr;
    out = std::strtof(text.c_str(), &end);
    return !text.empty() && *end == '\0' && std::isfinite(out);
}

std::string knownNames(const std::map<std::string, veh::ParameterEntry>& params) {
    std::string out;
    for (const auto& [name, p] : params) out += (out.empty() ? "" : " ") + name;
    return out;
}

// Waits for the storage write's COMMAND_ACK (re-sent a few times on silence).
int store(LiveLink& link) {
    veh::MavlinkCalibrationTransport transport(link.source());
    for (int attempt = 1; attempt <= 3; ++attempt) {
        const double sentAt = veh::monotonicSeconds();
        transport.sendStorageWrite();
        while (veh::monotonicSeconds() - sentAt < 1.5) {
            const auto ack = link.vehicle().state().snapshot().commandAck;
            if (ack.updatedAt >= sentAt &&
                ack.value.command == imu::mavlink::MAV_CMD_PREFLIGHT_STORAGE) {
                if (ack.value.result == imu::mavlink::MAV_RESULT_ACCEPTED) {
                    std::printf("stored (MAV_CMD_PREFLIGHT_STORAGE accepted)\n");
                    return kExitOk;
                }
                return fail(kExitFailure, "the device refused the storage write (MAV_RESULT " +
                                              std::to_string(ack.value.result) + ")");
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
    }
    return fail(kExitNoLink, "no COMMAND_ACK to MAV_CMD_PREFLIGHT_STORAGE after 3 tries");
}

// Sends every set, waits for each outcome; prints one line per parameter.
int writeAll(LiveLink& link, const std::vector<veh::ParameterDifference>& writes) {
    const double start = veh::monotonicSeconds();
    for (const auto& w : writes) link.vehicle().setParameter(w.name, w.file, w.type, start);
    std::map<std::string, veh::SetOutcome> outcomes;
    // The client gives up on its own (retries x echo timeout); this only guards a stuck link.
    while (outcomes.size() < writes.size() && veh::monotonicSeconds() - start < 30) {
        for (auto& o : link.vehicle().takeSetOutcomes()) outcomes[o.name] = o;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    int code = kExitOk;
    for (const auto& w : writes) {
        const auto it = outcomes.find(w.name);
        if (it != outcomes.end() && it->second.ok) {
            std::printf("%-16s %s -> %s (verified by echo)\n", w.name.c_str(),
                        formatValue(w.device).c_str(), formatValue(it->second.echoed).c_str());
            continue;
        }
        if (it != outcomes.end() && it->second.answered) {
            const std::string said = link.statusTextsSince(start, w.name);
            std::fprintf(stderr,
                         "imustation-cli param: %s %s refused: the device keeps %s (out of range "
                         "or read-only)%s%s\n",
                         w.name.c_str(), formatValue(w.file).c_str(),
                         formatValue(it->second.echoed).c_str(),
                         said.empty() ? "" : "; device: ", said.c_str());
            if (code == kExitOk) code = kExitFailure;
        } else {
            std::fprintf(stderr, "imustation-cli param: %s: %s\n", w.name.c_str(),
                         it != outcomes.end() ? it->second.message.c_str() : "no outcome in time");
            code = kExitNoLink;
        }
    }
    return code;
}

// The firmware's table (firmware/app/param_table.hpp), the rows matching any of `patterns`.
int info(const std::vector<std::string>& patterns) {
    int code = kExitOk;
    for (const auto& pattern : patterns) {
        bool any = false;
        for (const auto& d : imu::fw::app::kParamTable) {
            if (fnmatch(pattern.c_str(), d.name, 0) != 0) continue;
            // %.7g: the table's values as written (200, not 2e+02).
            std::printf("%-16s %-6s %-14s %.7g..%.7g default %.7g: %s\n", d.name,
                        d.type == imu::mavlink::MAV_PARAM_TYPE_REAL32 ? "REAL32" : "?",
                        *d.unit != '\0' ? d.unit : "-", double(d.min), double(d.max),
                        double(d.defaultValue), d.description);
            any = true;
        }
        if (!any) {
            fail(kExitUnknownParam, "the firmware has no parameter '" + pattern + "'");
            code = kExitUnknownParam;
        }
    }
    return code;
}

int runParam(const std::vector<std::string>& argv) {
    Args args(argv, {"timeout"}, {"store"});
    const double timeout = args.number("timeout", 10);
    if (!args.ok()) return fail(kExitUsage, args.error());
    const auto& pos = args.positional();
    if (!pos.empty() && pos[0] == "info") {
        if (args.has("store")) return fail(kExitUsage, "--store goes with set or load");
        const std::vector<std::string> names(pos.begin() + 1, pos.end());
        return info(names.empty() ? std::vector<std::string>{"*"} : names);
    }
    if (pos.size() < 2) return fail(kExitUsage, "expected ACTION SPEC ... (see --help)");
    const std::string action = pos[0];
    const std::vector<std::string> rest(pos.begin() + 2, pos.end());
    if (timeout <= 0) return fail(kExitUsage, "--timeout must be > 0");
    const bool writes = action == "set" || action == "load";
    if (args.has("store") && !writes) return fail(kExitUsage, "--store goes with set or load");

    // Check the command line (and read the file) before touching the link.
    std::vector<veh::ParameterFileEntry> wanted;
    if (action == "list") {
        if (!rest.empty()) return fail(kExitUsage, "list takes no arguments after SPEC");
    } else if (action == "get") {
        if (rest.empty()) return fail(kExitUsage, "get needs at least one NAME");
    } else if (action == "set") {
        if (rest.empty() || rest.size() % 2 != 0)
            return fail(kExitUsage, "set needs NAME VALUE pairs");
        for (std::size_t i = 0; i < rest.size(); i += 2) {
            veh::ParameterFileEntry e;
            e.name = rest[i];
            if (!parseValue(rest[i + 1], e.value))
                return fail(kExitUsage, e.name + ": '" + rest[i + 1] + "' is not a number");
            wanted.push_back(e);
        }
    } else if (action == "save" || action == "load" || action == "diff") {
        if (rest.size() != 1) return fail(kExitUsage, action + " needs one FILE");
        if (action != "save") {
            const auto file = veh::loadParameterFile(rest[0]);
            if (!file.opened) return fail(kExitInput, "cannot read " + rest[0]);
            for (const auto& e : file.errors) std::fprintf(stderr, "%s\n", e.c_str());
            if (!file.errors.empty())
                return fail(kExitInput, std::to_string(file.errors.size()) + " bad line(s) in " +
                                            rest[0] +
                                            (action == "load" ? ": nothing written" : ""));
            wanted = file.entries;
        }
    } else {
        return fail(kExitUsage,
                    "unknown action '" + action + "' (list get set save load diff info)");
    }

    LiveLink link;
    std::string error;
    if (const int code = link.open(pos[1], timeout, error); code != kExitOk)
        return fail(code, error);
    if (const int code = link.waitForParameters(timeout, error); code != kExitOk)
        return fail(code, error);
    const auto params = link.vehicle().state().snapshot().parameters;

    if (action == "list" || action == "get") {
        int code = kExitOk;
        const std::vector<std::string> patterns =
            action == "list" ? std::vector<std::string>{"*"} : rest;
        for (const auto& pattern : patterns) {
            bool any = false;
            for (const auto& [name, p] : params) {
                if (fnmatch(pattern.c_str(), name.c_str(), 0) != 0) continue;
                std::printf("%-16s %s\n", name.c_str(), formatValue(p.value).c_str());
                any = true;
            }
            if (!any) {
                fail(kExitUnknownParam, "unknown parameter '" + pattern +
                                            "' (the device has: " + knownNames(params) + ")");
                code = kExitUnknownParam;
            }
        }
        return code;
    }
    if (action == "save") {
        std::vector<veh::ParameterFileEntry> entries;
        for (const auto& [name, p] : params) entries.push_back({name, p.value, p.type});
        // The file's own writer, on stdout for '-'.
        const std::string path = rest[0] == "-" ? "/dev/stdout" : rest[0];
        std::fflush(stdout);
        if (!veh::saveParameterFile(path, entries, error)) return fail(kExitFailure, error);
        if (rest[0] != "-")
            std::printf("saved %zu parameters to %s\n", entries.size(), rest[0].c_str());
        return kExitOk;
    }

    const auto cmp = veh::compareParameters(wanted, params);
    for (const auto& name : cmp.unknown)
        fail(kExitUnknownParam, "unknown parameter '" + name + "'");
    if (!cmp.unknown.empty()) {
        std::fprintf(stderr, "imustation-cli param: the device has: %s\n",
                     knownNames(params).c_str());
        return action == "diff" ? kExitUnknownParam : fail(kExitUnknownParam, "nothing written");
    }
    if (action == "diff") {
        for (const auto& d : cmp.differ)
            std::printf("%-16s device %s  file %s\n", d.name.c_str(), formatValue(d.device).c_str(),
                        formatValue(d.file).c_str());
        std::printf("%zu differ, %zu same, %zu on the device not in %s\n", cmp.differ.size(),
                    cmp.same.size(), cmp.notInFile.size(), rest[0].c_str());
        return cmp.differ.empty() ? kExitOk : kExitFailure;
    }

    // set / load: a set of an equal value is still sent (and verified) for `set`.
    std::vector<veh::ParameterDifference> toWrite = cmp.differ;
    if (action == "set")
        for (const auto& name : cmp.same)
            for (const auto& e : wanted)
                if (e.name == name)
                    toWrite.push_back({name, e.value, e.value, params.at(name).type});
    if (action == "load")
        std::printf("%zu to write, %zu already equal\n", toWrite.size(), cmp.same.size());
    int code = toWrite.empty() ? kExitOk : writeAll(link, toWrite);
    if (code == kExitOk && args.has("store")) code = store(link);
    return code;
}

const imu::cli::Registration reg{"param", "Read, write, save, load and diff device parameters",
                                 kUsage, &runParam};

}  // namespace
