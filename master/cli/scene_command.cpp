// flowcave scene --print: the effective scene spec of a command line (a scene file with the
// options given on top) written as a scene file, so any session can be saved and reopened.
#include <cstdio>
#include <filesystem>
#include <memory>

#include <nlohmann/json.hpp>

#include "master/cli/commands.h"
#include "master/cli/scene_source.h"
#include "config/config_error.h"
#include "master/io/file_bytes.h"
#include "master/io/input_error.h"
#include "master/session/edit_script.h"

namespace fc {

namespace {
struct SceneCommand {
  SceneSource source;
  bool print = false;
  std::string out;
  std::string edits;  // applied in order: the spec a scripted session ends with
};
}  // namespace

CommandRun add_scene_command(CLI::App& app) {
  auto cmd = std::make_shared<SceneCommand>();
  CLI::App* sub = app.add_subcommand("scene", "The scene spec of a command line: --print writes it as a scene file (every key)");
  add_scene_source_options(*sub, cmd->source);
  sub->add_flag("--print", cmd->print, "write the effective scene as a scene file (to stdout, or -o FILE)");
  sub->add_option("-o,--out", cmd->out, "the scene file to write (written whole or not at all)");
  sub->add_option("--edits", cmd->edits, "apply the patches of this edits file in order: the scene a scripted session ends with");
  return [cmd, sub]() -> int {
    if (!sub->parsed()) return -1;
    SceneCommand& c = *cmd;
    if (!c.print && c.out.empty()) throw CLI::ValidationError("--print", "say --print (or -o FILE) to write the scene spec");
    SceneSpec spec = scene_spec_of(c.source);
    if (!c.edits.empty()) {
      for (const ScriptedEdit& e : read_edit_script(c.edits)) {
        try {
          spec = patched_spec(spec, e.patch);
        } catch (const ConfigError& x) {
          throw InputError(c.edits, e.line, "edit refused: " + std::string(x.what()));
        }
      }
    }
    const std::string text = to_json(spec).dump(2) + "\n";
    if (c.out.empty()) {
      std::fwrite(text.data(), 1, text.size(), stdout);
      return 0;
    }
    write_file_atomic(c.out, [&](std::ostream& o) { o << text; });
    std::fprintf(stderr, "flowcave: wrote the scene to %s\n", c.out.c_str());
    return 0;
  };
}

}  // namespace fc
