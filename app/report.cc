/// `gaitlab report OUTDIR`: writes OUTDIR/index.html (and the animation pages) from the run
/// folders of an earlier `gaitlab reproduce` (report/report.h).
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.h"
#include "gaitlab/report/report.h"

namespace gaitlab::app {

int write_report_and_tell(const std::filesystem::path& out_dir) {
  const auto result = report::write_report(out_dir);
  for (const auto& w : result.warnings) std::cerr << "warning: " << w << "\n";
  int animations = 0;
  for (const auto& row : result.rows) animations += row.animation.has_value();
  std::cout << "report: " << result.index.string() << " (" << result.rows.size() << " experiments, "
            << animations << " animations)\n";
  return kExitOk;
}

Command add_report_command(CLI::App& parent) {
  auto out = std::make_shared<std::string>("out");
  CLI::App* cmd = parent.add_subcommand(
      "report", "Write OUTDIR/index.html: the thesis's numbers beside ours, figures, animations");
  cmd->add_option("OUTDIR", *out, "The output folder of `gaitlab reproduce`")
      ->capture_default_str();
  cmd->footer(
      "One self-contained page (open it from the file system): a summary table with a row per "
      "thesis figure, then each experiment's figures, numbers, command, config, seed and "
      "version, and the environment. Exit code 2 if OUTDIR is not a folder.");
  return {cmd, [out] {
            std::error_code ec;
            if (!std::filesystem::is_directory(*out, ec)) {
              throw UsageError("OUTDIR " + *out + ": not a folder (run `gaitlab reproduce --out " +
                               *out + "` first)");
            }
            return write_report_and_tell(*out);
          }};
}

}  // namespace gaitlab::app
