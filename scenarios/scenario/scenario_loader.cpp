#include "scenarios/scenario/scenario_loader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <regex>

#include "common/atomic_file.h"
#include "common/error.h"
#include "common/text.h"
#include "robot/camera_spec.h"
#include "scenarios/scenario/default_scenario.h"
#include "scenarios/scenario/expectation_parse.h"
#include "scenarios/scenario/yaml_fields.h"

namespace ldt::scenarios {
namespace fs = std::filesystem;
namespace {

robot::BasePose2D PoseFrom(const YamlFields& f, const std::string& key) {
  const auto v = f.NumberList(key, 3);
  return robot::BasePose2D{v[0], v[1], v[2]};
}

Eigen::Vector2d Vec2From(const YamlFields& f, const std::string& key) {
  const auto v = f.NumberList(key, 2);
  return Eigen::Vector2d(v[0], v[1]);
}

// robot.motion: one of the base motion patterns
robot::BaseMotionSpec ParseMotion(const YamlFields& robot_fields) {
  robot::BaseMotionSpec spec;
  if (!robot_fields.Has("motion")) return spec;
  const YAML::Node node = robot_fields.Node("motion");
  // read the type first with a permissive key list, then re-check with the pattern's keys
  const YamlFields probe(node, robot_fields.file(), robot_fields.PathOf("motion"),
                         {"type", "pose", "start", "velocity", "back_and_forth", "distance",
                          "yaw_rate", "centre", "radius", "angular_speed", "start_angle", "points",
                          "speed", "segment_speeds", "loop", "yaw_blend_time"});
  const std::string type =
      probe.Choice("type", {"still", "translation", "rotation", "arc", "waypoints"}, "still");
  const std::string file = robot_fields.file(), path = robot_fields.PathOf("motion");
  if (type == "still") {
    const YamlFields f(node, file, path, {"type", "pose"});
    robot::StillMotion m;
    if (f.Has("pose")) m.pose = PoseFrom(f, "pose");
    spec.pattern = m;
  } else if (type == "translation") {
    const YamlFields f(node, file, path,
                       {"type", "start", "velocity", "back_and_forth", "distance"});
    robot::TranslationMotion m;
    if (f.Has("start")) m.start = PoseFrom(f, "start");
    if (f.Has("velocity")) m.velocity_mps = Vec2From(f, "velocity");
    m.back_and_forth = f.Bool("back_and_forth", m.back_and_forth);
    m.distance_m = f.Number("distance", m.distance_m);
    spec.pattern = m;
  } else if (type == "rotation") {
    const YamlFields f(node, file, path, {"type", "pose", "yaw_rate"});
    robot::RotationInPlaceMotion m;
    if (f.Has("pose")) m.pose = PoseFrom(f, "pose");
    m.yaw_rate_radps = f.Number("yaw_rate", m.yaw_rate_radps);
    spec.pattern = m;
  } else if (type == "arc") {
    const YamlFields f(node, file, path,
                       {"type", "centre", "radius", "angular_speed", "start_angle"});
    robot::ArcMotion m;
    if (f.Has("centre")) m.centre = Vec2From(f, "centre");
    m.radius_m = f.Number("radius", m.radius_m);
    m.angular_speed_radps = f.Number("angular_speed", m.angular_speed_radps);
    m.start_angle_rad = f.Number("start_angle", m.start_angle_rad);
    spec.pattern = m;
  } else {
    const YamlFields f(node, file, path,
                       {"type", "points", "speed", "segment_speeds", "loop", "yaw_blend_time"});
    robot::WaypointMotion m;
    for (const auto& p : f.PointList("points", 2)) m.points.emplace_back(p[0], p[1]);
    m.speed_mps = f.Number("speed", m.speed_mps);
    if (f.Has("segment_speeds")) {
      const YAML::Node s = f.Node("segment_speeds");
      if (!s.IsSequence())
        f.Fail("segment_speeds", "expected a list of numbers, got " + Describe(s));
      m.segment_speeds_mps = f.NumberList("segment_speeds", s.size());
    }
    m.loop = f.Bool("loop", m.loop);
    m.yaw_blend_time_s = f.Number("yaw_blend_time", m.yaw_blend_time_s);
    spec.pattern = m;
  }
  // pattern validation names the scenario keys; add the file for the user
  const auto problems = spec.Validate(path);
  if (!problems.empty()) throw InputError(file + ": " + problems.front());
  return spec;
}

sim::Behaviour ParseBehaviour(const YamlFields& f) {
  const std::string b = f.Choice(
      "behaviour", {"walk", "stand", "converse", "sit", "bend", "present", "follow_robot"}, "walk");
  if (b == "stand") return sim::Behaviour::kStand;
  if (b == "converse") return sim::Behaviour::kConverse;
  if (b == "sit") return sim::Behaviour::kSit;
  if (b == "bend") return sim::Behaviour::kBend;
  if (b == "present") return sim::Behaviour::kPresent;
  if (b == "follow_robot") return sim::Behaviour::kFollowRobot;
  return sim::Behaviour::kWalk;
}

// the most people a scenario may script, all groups together (each group: at most 500); 1,001
// people rendered no frame in 60 s
constexpr int kMaxPeople = 500;

// what is wrong with floor point (x, y) in `scene`: outside the walkable floor, or inside a wall;
// "" when neither
std::string FloorPointProblem(const scenes::SceneDescription& scene, double x, double y) {
  const scenes::Region& b = scene.bounds;
  if (x < b.min_x || x > b.max_x || y < b.min_y || y > b.max_y) {
    return "[" + FormatGeneral(x) + ", " + FormatGeneral(y) +
           "] is outside the walkable floor of " + scene.name + " (x in [" +
           FormatGeneral(b.min_x) + ", " + FormatGeneral(b.max_x) + "], y in [" +
           FormatGeneral(b.min_y) + ", " + FormatGeneral(b.max_y) + "])";
  }
  for (const scenes::Footprint& o : scene.obstacles) {
    if (o.kind != "wall") continue;
    const double dx = x - o.center_x, dy = y - o.center_y;
    const double lx = std::cos(o.yaw) * dx + std::sin(o.yaw) * dy;
    const double ly = -std::sin(o.yaw) * dx + std::cos(o.yaw) * dy;
    if (std::fabs(lx) < o.half_length && std::fabs(ly) < o.half_width) {
      return "[" + FormatGeneral(x) + ", " + FormatGeneral(y) + "] is inside a wall of " +
             scene.name + " (centre [" + FormatGeneral(o.center_x) + ", " +
             FormatGeneral(o.center_y) + "])";
    }
  }
  return "";
}

// people: the crowd script, one group per list entry; regions and points are checked against
// `scene` so that the error names the file and line
sim::CrowdSpec ParsePeople(const YamlFields& root, const scenes::SceneDescription& scene) {
  sim::CrowdSpec crowd;
  if (!root.Has("people")) return crowd;
  const YAML::Node list = root.Node("people");
  if (!list.IsSequence()) root.Fail("people", "expected a list of groups, got " + Describe(list));
  for (size_t i = 0; i < list.size(); ++i) {
    const YamlFields f(list[i], root.file(), "people[" + std::to_string(i) + "]",
                       {"count", "spawn_region", "spawn", "waypoints", "goal_region", "behaviour",
                        "start_time", "spawn_interval", "speed", "walk_together", "leave_at_end",
                        "loop", "action_duration", "clothing"});
    sim::PeopleGroupSpec g;
    g.count = f.Integer("count", 1);
    if (g.count < 1 || g.count > 500)
      f.Fail("count", "must be in [1, 500], got " + std::to_string(g.count));
    g.spawn_region = f.OptionalString("spawn_region");
    if (f.Has("spawn")) {
      const auto p = f.NumberList("spawn", 2);
      g.spawn_point = sim::FloorPoint{p[0], p[1]};
    }
    if (!g.spawn_region && !g.spawn_point) f.Fail("", "needs spawn_region or spawn");
    if (g.spawn_region && g.spawn_point) f.Fail("spawn", "give spawn_region or spawn, not both");
    if (g.spawn_point) {
      const std::string problem = FloorPointProblem(scene, g.spawn_point->x, g.spawn_point->y);
      if (!problem.empty()) f.Fail("spawn", problem);
    }
    if (f.Node("waypoints").IsDefined()) {
      const auto points = f.PointList("waypoints", 2);
      if (points.empty()) f.Fail("waypoints", "an empty list (leave the key out for none)");
      for (size_t k = 0; k < points.size(); ++k) {
        const std::string problem = FloorPointProblem(scene, points[k][0], points[k][1]);
        if (!problem.empty()) f.Fail("waypoints", "point " + std::to_string(k) + " " + problem);
        g.waypoints.push_back({points[k][0], points[k][1]});
      }
    }
    g.goal_region = f.OptionalString("goal_region");
    const auto check_region = [&](const char* key, const std::optional<std::string>& region) {
      if (!region) return;
      std::vector<std::string> known;
      for (const scenes::Region& r : scene.regions) known.push_back(r.name);
      if (std::find(known.begin(), known.end(), *region) == known.end())
        f.Fail(key, "scene " + scene.name + " has no region \"" + *region +
                        "\" (regions: " + Join(known, ", ") + ")");
    };
    check_region("spawn_region", g.spawn_region);
    check_region("goal_region", g.goal_region);
    g.behaviour = ParseBehaviour(f);
    g.start_time = f.Number("start_time", 0.0);
    if (g.start_time < 0) f.Fail("start_time", "must be >= 0");
    g.spawn_interval = f.Number("spawn_interval", 0.0);
    if (g.spawn_interval < 0) f.Fail("spawn_interval", "must be >= 0");
    g.speed = f.OptionalNumber("speed");
    if (g.speed && (*g.speed <= 0 || *g.speed > 3.0))
      f.Fail("speed", "must be in (0, 3] m/s, got " + std::to_string(*g.speed));
    g.walk_together = f.Bool("walk_together", false);
    g.leave_at_end = f.Bool("leave_at_end", true);
    g.loop = f.Bool("loop", false);
    g.action_duration = f.Number("action_duration", g.action_duration);
    if (g.action_duration <= 0) f.Fail("action_duration", "must be > 0");
    if (f.Has("clothing")) g.clothing = f.Choice("clothing", {"random", "similar"}, "random");
    crowd.groups.push_back(g);
  }
  int total = 0;
  for (const sim::PeopleGroupSpec& g : crowd.groups) total += g.count;
  if (total > kMaxPeople)
    root.Fail("people", "at most " + std::to_string(kMaxPeople) + " people in all, got " +
                            std::to_string(total) + " in " + std::to_string(crowd.groups.size()) +
                            " groups");
  return crowd;
}

sim::RenderQuality ParseRender(const YamlFields& root, std::optional<int>* width,
                               std::optional<int>* height) {
  sim::RenderQuality q;
  if (!root.Has("render")) return q;
  const YamlFields f =
      root.Child("render", {"width", "height", "offsamples", "shadowsize", "shadows", "numslices",
                            "numstacks", "numquads", "quality"});
  if (f.Has("quality")) {
    if (f.Choice("quality", {"fast", "mujoco_default"}, "fast") == "mujoco_default")
      q = sim::RenderQuality::MujocoDefaults();
  }
  q.offscreen_samples = f.Integer("offsamples", q.offscreen_samples);
  q.shadow_size = f.Integer("shadowsize", q.shadow_size);
  q.shadows = f.Bool("shadows", q.shadows);
  q.num_slices = f.Integer("numslices", q.num_slices);
  q.num_stacks = f.Integer("numstacks", q.num_stacks);
  q.num_quads = f.Integer("numquads", q.num_quads);
  try {
    q.ValidateOrThrow("render");
  } catch (const InputError& e) {
    throw InputError(f.file() + ": " + e.what());
  }
  if (f.Has("width")) {
    *width = f.Integer("width", 640);
    if (**width < 32 || **width > 4096) f.Fail("width", "must be in [32, 4096] px");
  }
  if (f.Has("height")) {
    *height = f.Integer("height", 480);
    if (**height < 32 || **height > 4096) f.Fail("height", "must be in [32, 4096] px");
  }
  return q;
}

OutputOptions ParseOutput(const YamlFields& root) {
  OutputOptions o;
  if (!root.Has("output")) return o;
  const YamlFields f = root.Child("output", {"min_visibility", "jpeg_quality", "depth", "ids"});
  o.min_visibility = f.Number("min_visibility", o.min_visibility);
  if (o.min_visibility < 0 || o.min_visibility > 1) f.Fail("min_visibility", "must be in [0, 1]");
  o.jpeg_quality = f.Integer("jpeg_quality", o.jpeg_quality);
  if (o.jpeg_quality < 10 || o.jpeg_quality > 100) f.Fail("jpeg_quality", "must be in [10, 100]");
  o.write_depth = f.Bool("depth", false);
  o.write_ids = f.Bool("ids", false);
  return o;
}

std::vector<uint64_t> SeedList(const YamlFields& f, const std::string& key) {
  std::vector<uint64_t> out;
  if (!f.Has(key)) return out;
  const YAML::Node n = f.Node(key);
  if (!n.IsSequence()) f.Fail(key, "expected a list of seeds, got " + Describe(n));
  for (size_t i = 0; i < n.size(); ++i) {
    const auto v = n[i].IsScalar() ? ParseInt(n[i].Scalar()) : std::nullopt;
    if (!v || *v < 0)
      f.Fail(key, "element " + std::to_string(i) + ": expected a seed >= 0, got " + Describe(n[i]));
    out.push_back(static_cast<uint64_t>(*v));
  }
  return out;
}

// "file:line: " of a mapping, for messages whose text already names the key path
std::string FileLine(const YamlFields& f) {
  const std::string where = f.Where();
  return where.substr(0, where.size() - f.path().size());
}

// lighting: preset and events (steps, ramps, flicker)
sim::LightingScheduleSpec ParseLighting(const YamlFields& root) {
  sim::LightingScheduleSpec spec;
  if (!root.Has("lighting")) return spec;
  const YamlFields f = root.Child("lighting", {"preset", "events"});
  spec.preset = f.Choice("preset", {"normal", "dark"}, "normal");
  if (f.Has("events")) {
    const YAML::Node list = f.Node("events");
    if (!list.IsSequence()) f.Fail("events", "expected a list of events, got " + Describe(list));
    for (size_t i = 0; i < list.size(); ++i) {
      const YamlFields e(
          list[i], f.file(), "lighting.events[" + std::to_string(i) + "]",
          {"type", "role", "time", "end_time", "level", "frequency", "depth", "square"});
      sim::LightingEvent ev;
      const std::string type = e.Choice("type", {"step", "ramp", "flicker"}, "step");
      ev.kind = type == "ramp"      ? sim::LightingEventKind::kRamp
                : type == "flicker" ? sim::LightingEventKind::kFlicker
                                    : sim::LightingEventKind::kStep;
      ev.role = e.Choice("role", {"all", "ceiling", "window", "lamp"}, "all");
      ev.time = e.RequiredNumber("time");
      if (ev.kind != sim::LightingEventKind::kStep)
        ev.end_time = e.RequiredNumber("end_time");
      else if (e.Has("end_time"))
        e.Fail("end_time", "a step has no end_time");
      if (ev.kind != sim::LightingEventKind::kFlicker) ev.level = e.RequiredNumber("level");
      ev.frequency = e.Number("frequency", ev.frequency);
      ev.depth = e.Number("depth", ev.depth);
      ev.square = e.Bool("square", ev.square);
      spec.events.push_back(ev);
    }
  }
  // the schedule's own checks name the field; add the file and line of the block
  try {
    spec.Validate();
  } catch (const InputError& e) {
    throw InputError(FileLine(f) + e.what());
  }
  return spec;
}

// camera_model: the sensor effects (auto-exposure, noise, motion blur, JPEG)
std::optional<sim::CameraModelConfig> ParseCameraModel(const YamlFields& root, uint64_t seed) {
  if (!root.Has("camera_model")) return std::nullopt;
  const YamlFields f = root.Child(
      "camera_model", {"enabled", "seed", "auto_exposure", "noise", "motion_blur", "jpeg"});
  if (!f.Bool("enabled", true)) return std::nullopt;
  sim::CameraModelConfig c;
  const auto own_seed = f.OptionalInteger("seed");
  if (own_seed && *own_seed < 0) f.Fail("seed", "must be >= 0");
  c.seed = own_seed ? static_cast<uint64_t>(*own_seed) : seed;
  if (f.Has("auto_exposure")) {
    const YamlFields a =
        f.Child("auto_exposure", {"enabled", "target_mean", "time_constant", "min_gain", "max_gain",
                                  "fixed_gain", "start_converged"});
    auto& ae = c.auto_exposure;
    ae.enabled = a.Bool("enabled", ae.enabled);
    ae.target_mean = a.Number("target_mean", ae.target_mean);
    ae.time_constant = a.Number("time_constant", ae.time_constant);
    ae.min_gain = a.Number("min_gain", ae.min_gain);
    ae.max_gain = a.Number("max_gain", ae.max_gain);
    ae.fixed_gain = a.Number("fixed_gain", ae.fixed_gain);
    ae.start_converged = a.Bool("start_converged", ae.start_converged);
  }
  if (f.Has("noise")) {
    const YamlFields n = f.Child("noise", {"enabled", "sigma_per_gain"});
    c.noise.enabled = n.Bool("enabled", c.noise.enabled);
    c.noise.sigma_per_gain = n.Number("sigma_per_gain", c.noise.sigma_per_gain);
  }
  if (f.Has("motion_blur")) {
    const YamlFields b =
        f.Child("motion_blur", {"enabled", "exposure_time", "min_length", "max_length"});
    c.motion_blur.enabled = b.Bool("enabled", c.motion_blur.enabled);
    c.motion_blur.exposure_time = b.Number("exposure_time", c.motion_blur.exposure_time);
    c.motion_blur.min_length = b.Number("min_length", c.motion_blur.min_length);
    c.motion_blur.max_length = b.Number("max_length", c.motion_blur.max_length);
  }
  if (f.Has("jpeg")) {
    const YamlFields j = f.Child("jpeg", {"enabled", "quality"});
    c.jpeg.enabled = j.Bool("enabled", c.jpeg.enabled);
    c.jpeg.quality = j.Integer("quality", c.jpeg.quality);
  }
  try {
    c.Validate();
  } catch (const InputError& e) {
    throw InputError(FileLine(f) + e.what());
  }
  return c;
}

// fps, frames (or duration), seed and the train / test seed lists
void ParseTiming(const YamlFields& root, ScenarioSpec* out) {
  ScenarioSpec& s = *out;
  s.fps = root.Number("fps", 30.0);
  if (s.fps < 1 || s.fps > 240) root.Fail("fps", "must be in [1, 240] frames/s");
  if (root.Has("frames") && root.Has("duration"))
    root.Fail("duration", "give frames or duration, not both");
  s.frames = root.Integer("frames", 150);
  if (root.Has("duration")) {
    const double d = root.Number("duration", 5.0);
    if (d <= 0) root.Fail("duration", "must be > 0 s");
    if (d * s.fps > kMaxFrames + 0.5)
      root.Fail("duration", "gives " + FormatGeneral(d * s.fps) + " frames at " +
                                FormatGeneral(s.fps) + " frames/s; at most " +
                                std::to_string(kMaxFrames));
    s.frames = static_cast<int>(std::lround(d * s.fps));
  }
  if (s.frames < 1 || s.frames > kMaxFrames)
    root.Fail("frames", "must be in [1, " + std::to_string(kMaxFrames) + "]");
  const auto seed = root.OptionalInteger("seed");
  if (seed && *seed < 0) root.Fail("seed", "must be >= 0");
  s.seed = seed ? static_cast<uint64_t>(*seed) : 1;
  s.train_seeds = SeedList(root, "train_seeds");
  s.test_seeds = SeedList(root, "test_seeds");
  for (uint64_t a : s.train_seeds)
    for (uint64_t b : s.test_seeds)
      if (a == b) root.Fail("test_seeds", "seed " + std::to_string(a) + " is also a train seed");
}

// robot: URDF and base motion; cameras: default all of the robot's
void ParseRobotAndCameras(const YamlFields& root, const std::string& base_dir, ScenarioSpec* out) {
  ScenarioSpec& s = *out;
  if (root.Has("robot")) {
    const YamlFields r = root.Child("robot", {"urdf", "motion"});
    s.robot_urdf = r.String("urdf", "default");
    s.motion = ParseMotion(r);
  }
  if (s.robot_urdf == "default") {
    s.robot = robot::LoadDefaultRobotModel();
  } else {
    fs::path p(s.robot_urdf);
    if (p.is_relative()) p = fs::path(base_dir) / p;
    s.robot = robot::LoadRobotModelFile(p.string());
  }

  s.cameras = root.Has("cameras") ? root.StringList("cameras") : s.robot.CameraNames();
  if (s.cameras.empty()) root.Fail("cameras", "at least one camera is needed");
  const std::string camera_problem = CameraListProblem(s.cameras, s.robot.CameraNames());
  if (!camera_problem.empty()) root.Fail("cameras", camera_problem);
}

}  // namespace

ScenarioSpec ParseScenario(const std::string& text, const std::string& source_name,
                           const std::string& base_dir) {
  YAML::Node doc;
  try {
    doc = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(source_name + ":" + std::to_string(e.mark.line + 1) +
                     ": invalid YAML: " + e.msg);
  }
  const YamlFields root(doc, source_name, "",
                        {"name", "description", "scene", "frames", "duration", "fps", "seed",
                         "train_seeds", "test_seeds", "robot", "cameras", "people", "render",
                         "output", "lighting", "camera_model", "expectations", "tiers"});
  ScenarioSpec s;
  s.source = source_name;
  s.source_text = text;
  s.name = root.RequiredString("name");
  if (!std::regex_match(s.name, std::regex("[a-z0-9_]+")))
    root.Fail("name", "use lower-case letters, digits and '_' only, got \"" + s.name + "\"");
  s.description = root.String("description", "");
  s.scene = root.RequiredString("scene");
  const auto names = scenes::SceneNames();
  if (std::find(names.begin(), names.end(), s.scene) == names.end()) {
    const std::string list = Join(names, ", ");
    root.Fail("scene", "unknown scene \"" + s.scene + "\" (known: " + list + ")");
  }
  ParseTiming(root, &s);
  s.scene_options.seed = s.seed;

  ParseRobotAndCameras(root, base_dir, &s);

  s.crowd = ParsePeople(root, scenes::BuildScene(s.scene, s.scene_options));
  std::optional<int> width, height;
  s.quality = ParseRender(root, &width, &height);
  if (width || height) {
    for (auto& cam : s.robot.cameras) {
      cam.width = width.value_or(cam.width);
      cam.height = height.value_or(cam.height);
      robot::ComputeIntrinsics(&cam);
    }
  }
  s.output = ParseOutput(root);
  s.lighting = ParseLighting(root);
  s.camera_model = ParseCameraModel(root, s.seed);
  ParseRegressionKeys(root, &s);  // expectations: and tiers: (scenarios/regress/)
  return s;
}

ScenarioSpec LoadScenarioFile(const std::string& path) {
  const std::string text = ReadFile(path);
  const fs::path p(path);
  return ParseScenario(text, path, p.has_parent_path() ? p.parent_path().string() : ".");
}

ScenarioSpec LoadDefaultScenario() {
  return ParseScenario(DefaultScenarioYaml(), "<default scenario>");
}

void ApplyOverrides(ScenarioSpec* spec, std::optional<int> frames, std::optional<uint64_t> seed,
                    const std::vector<std::string>& cameras) {
  if (frames) {
    if (*frames < 1 || *frames > kMaxFrames)
      throw InputError("--frames: must be in [1, " + std::to_string(kMaxFrames) + "], got " +
                       std::to_string(*frames));
    spec->frames = *frames;
  }
  if (seed) {
    spec->seed = *seed;
    spec->scene_options.seed = *seed;
  }
  if (!cameras.empty()) {
    const std::string problem = CameraListProblem(cameras, spec->robot.CameraNames());
    if (!problem.empty()) throw InputError("--cameras: " + problem);
    spec->cameras = cameras;
  }
}

std::string CameraListProblem(const std::vector<std::string>& cameras,
                              const std::vector<std::string>& robot_cameras) {
  for (size_t i = 0; i < cameras.size(); ++i) {
    const std::string& c = cameras[i];
    if (std::find(robot_cameras.begin(), robot_cameras.end(), c) == robot_cameras.end())
      return "robot has no camera \"" + c + "\" (cameras: " + Join(robot_cameras, ", ") + ")";
    if (std::find(cameras.begin(), cameras.begin() + i, c) != cameras.begin() + i)
      return "camera \"" + c + "\" is listed twice";
  }
  return "";
}

}  // namespace ldt::scenarios

namespace ldt::scenarios {
const std::string& DefaultScenarioYaml() {
  return EmbeddedDefaultScenarioYaml();
}
}  // namespace ldt::scenarios
