#include "vehicle/param_compare.hpp"

#include <set>

namespace imu::vehicle {

ParameterComparison compareParameters(const std::vector<ParameterFileEntry>& file,
                                      const std::map<std::string, ParameterEntry>& device) {
    ParameterComparison c;
    std::set<std::string> inFile;
    for (const auto& e : file) {
        inFile.insert(e.name);
        const auto it = device.find(e.name);
        if (it == device.end()) {
            c.unknown.push_back(e.name);
        } else if (it->second.value == e.value) {
            c.same.push_back(e.name);
        } else {
            c.differ.push_back({e.name, it->second.value, e.value, it->second.type});
        }
    }
    for (const auto& [name, entry] : device)
        if (!inFile.count(name)) c.notInFile.push_back(name);
    return c;
}

}  // namespace imu::vehicle
