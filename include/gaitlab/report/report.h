#pragma once
/// The reproduction report: one self-contained page, OUTDIR/index.html, over the run folders of
/// `gaitlab reproduce` (OUTDIR/<experiment>/metrics.json, figures, config.toml, animation.json)
/// and OUTDIR/summary.json when present. It shows a summary table with one row per thesis
/// figure or table (the registry's thesis_ref), then per experiment its figures, numbers,
/// the command and config that reproduce it, seed and version, and the run's environment.
/// Figures are referenced by relative paths that are checked to exist; walking experiments
/// with an animation.json get OUTDIR/<experiment>/animation.html (io/viewer.h) linked.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace gaitlab::report {

/// How to write the report.
struct ReportOptions {
  bool animations = true;                 // write animation.html beside each animation.json
  std::string program = "build/gaitlab";  // the program as shown in the commands
};

/// One row of the summary table, as written (also used by the tests to check the page).
struct ReportRow {
  std::string name;        // experiment name, e.g. "fig4-3"
  std::string thesis_ref;  // "Fig. 4-3"
  std::string title;
  std::string status;  // "passed", "failed" (summary.json), "not run" (no metrics.json)
  int compared = 0;    // metrics with a thesis value or a reference and a tolerance
  int agreeing = 0;
  int disagreeing = 0;
  std::optional<double> wall_time_s;         // the run's, from summary.json or metrics.json
  std::vector<std::string> figures;          // relative to OUTDIR, each checked to exist
  std::vector<std::string> missing_figures;  // listed by metrics.json but not on disk
  std::optional<std::string> animation;      // relative path of animation.html
};

/// What write_report produced.
struct ReportResult {
  std::filesystem::path index;        // OUTDIR/index.html
  std::vector<ReportRow> rows;        // in the order of the summary table
  std::vector<std::string> warnings;  // e.g. the viewer bundle missing; also in the page
};

/// Writes OUTDIR/index.html (atomically) and the animation pages. Rows: every registered
/// experiment in registry order, then any other folder of OUTDIR holding a metrics.json.
/// Throws std::runtime_error naming the file when OUTDIR does not exist or a metrics.json or
/// summary.json cannot be parsed.
ReportResult write_report(const std::filesystem::path& out_dir, const ReportOptions& options = {});

}  // namespace gaitlab::report
