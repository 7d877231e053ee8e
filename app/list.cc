/// `gaitlab list`: the registered experiments, one a line: name, thesis reference, title.
#include <algorithm>
#include <iostream>

#include "commands.h"
#include "gaitlab/experiments/experiment.h"

namespace gaitlab::app {

Command add_list_command(CLI::App& parent) {
  CLI::App* cmd = parent.add_subcommand("list", "List the registered experiments");
  return {cmd, [] {
            const auto experiments = experiments::registry();
            if (experiments.empty()) {
              std::cout << "no experiments registered\n";
              return kExitOk;
            }
            std::size_t name_width = 4;
            std::size_t ref_width = 6;
            for (const auto& e : experiments) {
              name_width = std::max(name_width, e.name.size());
              ref_width = std::max(ref_width, e.thesis_ref.size());
            }
            const auto pad = [](std::string_view s, std::size_t width) {
              return std::string(s) + std::string(width - s.size() + 2, ' ');
            };
            std::cout << pad("NAME", name_width) << pad("THESIS", ref_width) << "TITLE\n";
            for (const auto& e : experiments) {
              std::cout << pad(e.name, name_width) << pad(e.thesis_ref, ref_width) << e.title
                        << "\n";
            }
            return kExitOk;
          }};
}

}  // namespace gaitlab::app
