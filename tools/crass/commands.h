#pragma once

#include <string>
#include <vector>

namespace crass::cli {

int
fillCommand(const std::vector<std::string>& args);
int
runCommand(const std::vector<std::string>& args);
int
stagesCommand(const std::vector<std::string>& args);
int
amdCommand(const std::vector<std::string>& args);
int
synthCommand(const std::vector<std::string>& args);
int
cutCommand(const std::vector<std::string>& args);
int
assessCommand(const std::vector<std::string>& args);

} // namespace crass::cli
