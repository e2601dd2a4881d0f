// `swarmmap version`: the version and the libraries it was built with.
#include <box2d/box2d.h>
#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "command_registry.hpp"

namespace swarmmap::cli {
namespace {
const CommandRegistration reg{
    {"version", "Print the version and the library versions", 900, [](CLI::App&) -> CommandRunner {
       return [] {
         fmt::print("swarmmap {}\nbox2d {}.{}.{}\nfmt {}\n", SWARMMAP_VERSION, b2_version.major,
                    b2_version.minor, b2_version.revision, FMT_VERSION);
         return 0;
       };
     }}};
}  // namespace
}  // namespace swarmmap::cli
