#include "scenarios/run/run_config.h"

#include <sstream>

#include "common/atomic_file.h"
#include "common/config_fields.h"
#include "common/error.h"
#include "scenarios/scenario/yaml_fields.h"

namespace ldt::scenarios {
namespace {

// Reads the declared fields (VisitFields) that one YAML section gives; the others keep their value.
class YamlFieldReader {
 public:
  explicit YamlFieldReader(YamlFields fields) : f_(std::move(fields)) {}
  void operator()(const char* name, double* x, const Limits&, const char*) {
    if (f_.Has(name)) *x = f_.Number(name, *x);
  }
  void operator()(const char* name, int* x, const Limits&, const char*) {
    if (f_.Has(name)) *x = f_.Integer(name, *x);
  }
  void operator()(const char* name, bool* x, const Limits&, const char*) {
    if (f_.Has(name)) *x = f_.Bool(name, *x);
  }
  void operator()(const char* name, std::string* x, const Limits&, const char*) {
    if (f_.Has(name)) *x = f_.String(name, *x);
  }
  void operator()(const char* name, std::optional<double>* x, const Limits&, const char*) {
    if (f_.Has(name)) *x = f_.Number(name, 0.0);
  }
  void operator()(const char* name, std::optional<int>* x, const Limits&, const char*) {
    if (f_.Has(name)) *x = f_.Integer(name, 0);
  }

 private:
  YamlFields f_;
};

// The `ldtrack:` section: the track-management overrides and the weights file.
struct LdtrackSection {
  tracker::ldtrack::TrackManagementOverrides* overrides;
  std::string* weights;
  template <class Visitor>
  void VisitFields(Visitor& v) {
    overrides->VisitFields(v);
    v("weights", weights, AnyValue(),
      "LDTrack tracker and detector weights (.pt with its .json); empty: the committed weights");
  }
};

// Calls f(name, section) for each section of `c`, in RunConfigSections() order; each section
// has VisitFields.
template <class F>
void ForEachSection(RunConfig* c, F&& f) {
  f("sort", c->trackers.sort);
  f("deepsort", c->trackers.deepsort);
  f("bytetrack", c->trackers.bytetrack);
  LdtrackSection ldtrack{&c->ldtrack, &c->trackers.ldtrack_weights};
  f("ldtrack", ldtrack);
  f("sim_detector", c->sim_detector);
  f("hog", c->hog);
}

// a Validate() error carries the field name; prefix the file so the user knows where to look
template <typename Config>
void ValidateIn(const Config& config, const std::string& file) {
  try {
    config.Validate();
  } catch (const InputError& e) {
    throw InputError(file + ": " + e.what());
  }
}

}  // namespace

void RunConfig::Validate() const {
  trackers.sort.Validate();
  trackers.deepsort.Validate();
  trackers.bytetrack.Validate();
  sim_detector.Validate();
  hog.Validate();
  ValidateFields(ldtrack, "ldtrack");
}

std::string RunConfigReference() {
  RunConfig defaults;
  std::ostringstream out;
  out << "# ldtrack run --config FILE.yaml: every section and key with its default value, range "
         "and\n"
         "# meaning (ldtrack: unset keys keep the LDTrack weights' JSON values). Give only what "
         "you\n"
         "# change; an unknown section or key is an error.\n";
  ForEachSection(&defaults, [&](const char* name, auto& section) {
    out << name << ":\n";
    for (const FieldDoc& d : FieldDocs(section)) {
      out << "  " << (d.value == "unset" ? "# " : "") << d.name << ": "
          << (d.value == "unset" ? "" : d.value) << "  # "
          << (d.range.empty() ? "" : d.range + "; ") << d.doc << "\n";
    }
  });
  return out.str();
}

std::vector<std::string> RunConfigSections() {
  return {"sort", "deepsort", "bytetrack", "ldtrack", "sim_detector", "hog"};
}

RunConfig ParseRunConfig(const std::string& text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(file + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML (" + e.msg +
                     ")");
  }
  RunConfig config;
  if (!root || root.IsNull()) return config;  // an empty file keeps every default
  const YamlFields top(root, file, "", RunConfigSections());
  ForEachSection(&config, [&](const char* name, auto& section) {
    if (!top.Has(name)) return;
    std::vector<std::string> keys;
    for (const FieldDoc& d : FieldDocs(section)) keys.push_back(d.name);
    YamlFieldReader reader(top.Child(name, keys));
    section.VisitFields(reader);
  });
  ValidateIn(config, file);
  return config;
}

RunConfig LoadRunConfig(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path))
    throw InputError(path.string() + ": run config file not found");
  return ParseRunConfig(ReadFile(path), path.string());
}

}  // namespace ldt::scenarios
