#include "scenarios/tune/tune_outputs.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/line_chart.h"
#include "common/text.h"

namespace ldt::scenarios {
namespace fs = std::filesystem;
namespace {

bool IsCount(const std::string& c) {
  return c == "IDSW" || c == "FP" || c == "FN";
}

std::string Cell(const std::string& column, double v) {
  return IsCount(column) ? std::to_string(static_cast<long long>(v)) : FormatFixed(v, 6);
}

void WritePng(const fs::path& path, const cv::Mat& image) {
  std::vector<unsigned char> bytes;
  LDT_CHECK(cv::imencode(".png", image, bytes), "PNG encoding failed for " << path.string());
  WriteFileAtomic(path, bytes);
}

void Text(cv::Mat& img, const std::string& s, cv::Point at, double scale = 0.45,
          cv::Scalar colour = {0, 0, 0}) {
  cv::putText(img, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, colour, 1, cv::LINE_AA);
}

// metric over axes 0 and 1 (best over the others): a viridis grid with the values written in
cv::Mat Heatmap(const TuneResult& r) {
  const size_t nx = r.axes[1].values.size(), ny = r.axes[0].values.size();
  std::vector<double> best(nx * ny, -std::numeric_limits<double>::infinity());
  size_t rest = 1;
  for (size_t k = 2; k < r.axes.size(); ++k) rest *= r.axes[k].values.size();
  for (const TuneRow& row : r.rows) {
    const size_t cell = row.point / rest;  // (y, x) of the first two axes
    best[cell] = std::max(best[cell], row.metrics.at(r.metric));
  }
  const double lo = *std::min_element(best.begin(), best.end()),
               hi = *std::max_element(best.begin(), best.end());
  const int cw = 70, ch = 34, left = 90, top = 50;
  cv::Mat img(top + ch * static_cast<int>(ny) + 50, left + cw * static_cast<int>(nx) + 20, CV_8UC3,
              cv::Scalar(255, 255, 255));
  cv::Mat level(1, 1, CV_8UC1), colour;
  for (size_t y = 0; y < ny; ++y)
    for (size_t x = 0; x < nx; ++x) {
      const double v = best[y * nx + x];
      level.at<uint8_t>(0, 0) =
          static_cast<uint8_t>(hi > lo ? std::lround(255 * (v - lo) / (hi - lo)) : 128);
      cv::applyColorMap(level, colour, cv::COLORMAP_VIRIDIS);
      const cv::Vec3b c = colour.at<cv::Vec3b>(0, 0);
      const cv::Rect cellr(left + cw * static_cast<int>(x), top + ch * static_cast<int>(y), cw, ch);
      cv::rectangle(img, cellr, cv::Scalar(c[0], c[1], c[2]), cv::FILLED);
      const bool dark = level.at<uint8_t>(0, 0) < 128;
      Text(img, FormatFixed(v, 3), {cellr.x + 10, cellr.y + 22}, 0.45,
           dark ? cv::Scalar(255, 255, 255) : cv::Scalar(0, 0, 0));
    }
  for (size_t x = 0; x < nx; ++x)
    Text(img, r.axes[1].values[x], {left + cw * static_cast<int>(x) + 10, top - 8});
  for (size_t y = 0; y < ny; ++y)
    Text(img, r.axes[0].values[y], {10, top + ch * static_cast<int>(y) + 22});
  Text(img,
       r.metric + " (" + r.tracker + "): rows " + r.axes[0].name + ", columns " + r.axes[1].name,
       {10, 20}, 0.5);
  Text(img, "best over the other parameters", {10, img.rows - 15}, 0.4);
  return img;
}

// metric against one axis (best over the others), values evenly spaced along x
cv::Mat LinePlot(const TuneResult& r, size_t axis) {
  LineSeries line{r.metric, {}, BestAlongAxis(r, axis)};
  for (size_t i = 0; i < line.y.size(); ++i) line.x.push_back(static_cast<double>(i));
  LineChartSpec spec;
  spec.title = r.metric + " vs " + r.axes[axis].name + " (" + r.tracker +
               ", best over the other parameters)";
  spec.x_label = r.axes[axis].name;
  spec.x_categories = r.axes[axis].values;
  spec.width = 560;
  spec.height = 360;
  return DrawLineChart(spec, {line});
}

}  // namespace

std::vector<double> BestAlongAxis(const TuneResult& r, size_t axis) {
  std::vector<double> best(r.axes[axis].values.size(), -std::numeric_limits<double>::infinity());
  for (const TuneRow& row : r.rows) {
    const size_t i =
        std::find(r.axes[axis].values.begin(), r.axes[axis].values.end(), row.values[axis]) -
        r.axes[axis].values.begin();
    best[i] = std::max(best[i], row.metrics.at(r.metric));
  }
  return best;
}

std::string TuneCsv(const TuneResult& r) {
  std::string csv = "point";
  for (const GridAxis& a : r.axes) csv += "," + a.name;
  for (const std::string& c : TuneColumns()) csv += "," + c;
  csv += "\n";
  for (const TuneRow& row : r.rows) {
    csv += std::to_string(row.point);
    for (const std::string& v : row.values) csv += "," + v;
    for (const std::string& c : TuneColumns()) csv += "," + Cell(c, row.metrics.at(c));
    csv += "\n";
  }
  return csv;
}

std::string TuneMarkdown(const TuneResult& r) {
  std::string md = "# ldtrack tune: " + r.tracker + " (detector " + r.detector + ")\n\n";
  std::string scen;
  for (const auto& s : r.scenarios) scen += (scen.empty() ? "" : ", ") + s;
  md += "- scenarios: " + scen + "\n- metric: " + r.metric +
        " (higher is better); grid points: " + std::to_string(r.rows.size()) + " of " +
        std::to_string(r.grid_size) + " (shard " + r.shard + ")\n";
  if (!r.rows.empty()) {
    const TuneRow& b = BestRow(r);
    std::string p;
    for (size_t k = 0; k < r.axes.size(); ++k)
      p += (p.empty() ? "" : ", ") + r.axes[k].name + " = " + b.values[k];
    md += "- best: point " + std::to_string(b.point) + " (" + p + "): " + r.metric + " " +
          FormatFixed(b.metrics.at(r.metric), 4) + "\n";
  }
  md += "\n| point |";
  for (const GridAxis& a : r.axes) md += " " + a.name + " |";
  for (const std::string& c : TuneColumns()) md += " " + c + " |";
  md += "\n|---|";
  for (size_t k = 0; k < r.axes.size() + TuneColumns().size(); ++k) md += "---|";
  md += "\n";
  for (const TuneRow& row : r.rows) {
    md += "| " + std::to_string(row.point) + " |";
    for (const std::string& v : row.values) md += " " + v + " |";
    for (const std::string& c : TuneColumns())
      md += " " +
            (IsCount(c) ? std::to_string(static_cast<long long>(row.metrics.at(c)))
                        : FormatFixed(row.metrics.at(c), 4)) +
            " |";
    md += "\n";
  }
  return md;
}

std::string BestYaml(const TuneResult& r) {
  const TuneRow& b = BestRow(r);
  std::string scen;
  for (const auto& s : r.scenarios) scen += (scen.empty() ? "" : ", ") + s;
  std::string y = "# best grid point of `ldtrack tune` (" + r.metric + " " +
                  FormatFixed(b.metrics.at(r.metric), 4) + ", point " + std::to_string(b.point) +
                  " of " + std::to_string(r.grid_size) + ")\n";
  y += "# scenarios: " + scen + "; detector " + r.detector + "\n";
  y += "# use: ldtrack run SCENARIO --tracker " + r.tracker + " --config best.yaml\n";
  return y + GridPointYaml(r.tracker, r.axes, b.values);
}

void WriteTuneOutputs(const TuneResult& r, const fs::path& out) {
  // an earlier tune's best.yaml and plots (other axes, a full grid) must not stay beside these
  if (fs::is_directory(out)) {
    for (const auto& e : fs::directory_iterator(out)) {
      const std::string name = e.path().filename().string();
      const bool plot =
          e.path().extension() == ".png" && (name == "heatmap.png" || name.rfind("line_", 0) == 0);
      if (plot || name == "best.yaml") fs::remove(e.path());
    }
  }
  nlohmann::json axes = nlohmann::json::array();
  for (const GridAxis& a : r.axes)
    axes.push_back({{"argument", a.argument}, {"name", a.name}, {"values", a.values}});
  const nlohmann::json meta = {{"tool", "ldtrack tune"}, {"tracker", r.tracker},
                               {"detector", r.detector}, {"metric", r.metric},
                               {"axes", axes},           {"scenarios", r.scenarios},
                               {"shard", r.shard},       {"grid_size", r.grid_size}};
  WriteFileAtomic(out / "tune.json", meta.dump(2) + "\n");
  WriteFileAtomic(out / "tune.csv", TuneCsv(r));
  WriteFileAtomic(out / "tune.md", TuneMarkdown(r));
  if (r.rows.size() != r.grid_size || r.rows.empty()) return;
  WriteFileAtomic(out / "best.yaml", BestYaml(r));
  if (r.axes.size() >= 2) WritePng(out / "heatmap.png", Heatmap(r));
  for (size_t k = 0; k < r.axes.size(); ++k)
    WritePng(out / ("line_" + r.axes[k].name + ".png"), LinePlot(r, k));
}

TuneResult ReadTuneOutputs(const fs::path& dir) {
  const fs::path json_file = dir / "tune.json", csv_file = dir / "tune.csv";
  if (!fs::is_regular_file(json_file))
    throw InputError(json_file.string() + ": not found (not a tune output folder?)");
  TuneResult r;
  try {
    const nlohmann::json j = nlohmann::json::parse(ReadFile(json_file));
    if (j.at("tool").get<std::string>() != "ldtrack tune")
      throw InputError(json_file.string() + ": not a tune.json");
    r.tracker = j.at("tracker").get<std::string>();
    r.detector = j.at("detector").get<std::string>();
    r.metric = j.at("metric").get<std::string>();
    r.scenarios = j.at("scenarios").get<std::vector<std::string>>();
    r.shard = j.at("shard").get<std::string>();
    r.grid_size = j.at("grid_size").get<size_t>();
    for (const auto& a : j.at("axes"))
      r.axes.push_back({a.at("argument").get<std::string>(), a.at("name").get<std::string>(),
                        a.at("values").get<std::vector<std::string>>()});
  } catch (const nlohmann::json::exception& e) {
    throw InputError(json_file.string() + ": malformed tune.json: " + e.what());
  }
  if (r.grid_size != GridSize(r.axes))
    throw InputError(json_file.string() + ": grid_size " + std::to_string(r.grid_size) +
                     " is not the product of its axes' value counts (" +
                     std::to_string(GridSize(r.axes)) + ")");
  const std::vector<std::string> lines = Split(ReadFile(csv_file), '\n');
  const size_t columns = 1 + r.axes.size() + TuneColumns().size();
  for (size_t i = 1; i < lines.size(); ++i) {
    if (Trim(lines[i]).empty()) continue;
    const std::vector<std::string> cells = Split(lines[i], ',');
    const std::string where = csv_file.string() + ":" + std::to_string(i + 1) + ": ";
    if (cells.size() != columns)
      throw InputError(where + "expected " + std::to_string(columns) + " columns");
    TuneRow row;
    const auto point = ParseInt(cells[0]);
    if (!point || *point < 0 || static_cast<size_t>(*point) >= r.grid_size)
      throw InputError(where + "bad point index");
    row.point = static_cast<size_t>(*point);
    row.values.assign(cells.begin() + 1, cells.begin() + 1 + static_cast<long>(r.axes.size()));
    if (row.values != GridPointValues(r.axes, row.point))
      throw InputError(where + "the values " + Join(row.values, ",") + " are not grid point " +
                       std::to_string(row.point) + "'s (" +
                       Join(GridPointValues(r.axes, row.point), ",") + ")");
    for (size_t c = 0; c < TuneColumns().size(); ++c) {
      const std::string& cell = cells[1 + r.axes.size() + c];
      const auto v = ParseDouble(cell);
      if (!v || !std::isfinite(*v))
        throw InputError(where + "bad " + TuneColumns()[c] + " value \"" + cell +
                         "\" (a finite number is expected)");
      row.metrics[TuneColumns()[c]] = *v;
    }
    r.rows.push_back(std::move(row));
  }
  return r;
}

}  // namespace ldt::scenarios
