// `ldtrack preview`: a contact sheet of a scenario (cameras x times, ground-truth boxes drawn).
#include <iostream>
#include <memory>

#include "common/error.h"
#include "common/text.h"
#include "scenarios/cli/commands.h"
#include "scenarios/cli/scenario_args.h"
#include "scenarios/preview/contact_sheet.h"

namespace ldt::cli {

void RegisterPreviewCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "preview",
      "Write a contact sheet of a scenario: the cameras as columns, several times as rows, the\n"
      "ground-truth full boxes drawn with person ids (distractors dashed grey), a header line per\n"
      "row with scenario, time and lighting level. Without SCENARIO the embedded default is used.");
  auto args = std::make_shared<ScenarioArgs>();
  auto out = std::make_shared<std::string>();
  auto times = std::make_shared<std::string>();
  auto options = std::make_shared<scenarios::ContactSheetOptions>();
  AddScenarioArgs(cmd, args.get());
  cmd->add_option("-o,--out", *out, "Output PNG file (written atomically)")->required();
  cmd->add_option("--times", *times,
                  "Comma-separated times in seconds, one row each (e.g. 0,2.5,5)");
  cmd->add_option("--rows", options->rows,
                  "Rows spread evenly over the scenario when --times is not given")
      ->default_val(4);
  cmd->add_option("--cell-width", options->cell_width, "Width of one camera image on the sheet, px")
      ->default_val(320);
  cmd->callback([=]() {
    const scenarios::ScenarioSpec spec = LoadScenarioFromArgs(*args);
    scenarios::ContactSheetOptions o = *options;
    o.times_s.clear();
    if (!times->empty()) {
      for (const std::string& item : Split(*times, ',')) {
        const auto t = ParseDouble(Trim(item));
        if (!t) throw InputError("--times: expected numbers in seconds, got \"" + item + "\"");
        o.times_s.push_back(*t);
      }
    }
    const cv::Mat sheet = scenarios::RenderContactSheet(spec, o);
    scenarios::WriteContactSheet(sheet, *out);
    std::cout << "contact sheet of " << spec.name << ": " << sheet.cols << "x" << sheet.rows
              << " px -> " << *out << "\n";
  });
}

}  // namespace ldt::cli
