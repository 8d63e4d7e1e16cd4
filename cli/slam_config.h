#pragma once
// SLAM options from a JSON file (`--slam-config FILE` of slam, map and serve): every field of
// SlamOptions under its own name, the motion model, scan matcher and correlative matcher as
// nested objects of theirs (mapping/slam/*.h say what each is and why its default is what it
// is). A key the file leaves out keeps its default; an unknown key or a wrong type is refused
// with its path, and the whole is validated (SlamOptions::Validate). `richmap slam
// --print-slam-config` prints every default in this shape (config/slam.json is that output).

#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/flags.h"
#include "mapping/common/status.h"
#include "mapping/fusion/rich_mapper.h"
#include "mapping/slam/rbpf_slam.h"

namespace richmap::cli {

// `base`: the options before the file (the command's defaults).
StatusOr<SlamOptions> ParseSlamConfig(const std::string& json_text, const std::string& source_name, SlamOptions base = {});
StatusOr<SlamOptions> LoadSlamConfig(const std::string& path, SlamOptions base = {});
nlohmann::json SlamConfigJson(const SlamOptions& options);

// Declares --slam-config FILE.
void AddSlamConfigFlag(Flags* flags);
// The command's SLAM options: `base` (its flags' values, defaults included), then the file of
// --slam-config over them, then again whichever of `flag_names` the user gave (a flag on the
// command line beats the file). `apply(name, options)` sets one flag's value.
StatusOr<SlamOptions> SlamOptionsFromFlags(const Flags& flags, SlamOptions base, const std::vector<std::string>& flag_names,
                                           const std::function<void(const std::string&, SlamOptions*)>& apply);

// Declares --backend rbpf|graph with `default_backend` (`slam` also offers rbpf+graph), and
// reads rbpf or graph.
void AddBackendFlag(Flags* flags, const std::string& default_backend, bool offer_filter_then_graph = false);
StatusOr<SlamBackend> BackendFromFlags(const Flags& flags);
// With the graph, says on stderr (as `command: ...`) that whichever of the filter's flags
// (--particles, --seed) the user gave change nothing.
void NoteFilterFlagsUnused(const Flags& flags, SlamBackend backend, const std::string& command);

}  // namespace richmap::cli
