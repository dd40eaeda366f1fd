#include "sim/dataset/frame_record.h"

#include <Eigen/Geometry>

namespace ldt::sim {
namespace {

PoseState PoseFromName(const std::string& s) {
  if (s == "walk") return PoseState::kWalk;
  if (s == "sit") return PoseState::kSit;
  if (s == "bend") return PoseState::kBend;
  if (s == "gesture") return PoseState::kGesture;
  return PoseState::kStand;
}

Occluder OccluderFromName(const std::string& s) {
  if (s == "person") return Occluder::kPerson;
  if (s == "scene") return Occluder::kScene;
  if (s == "robot") return Occluder::kRobot;
  if (s == "border") return Occluder::kBorder;
  return Occluder::kNone;
}

}  // namespace

FrameRecord MakeFrameRecord(int frame, double time_s, double lighting, const CameraView& view,
                            const std::vector<PersonTruth>& people) {
  FrameRecord r;
  r.frame = frame;
  r.time_s = time_s;
  r.lighting = lighting;
  r.fx = view.fx;
  r.fy = view.fy;
  r.cx = view.cx;
  r.cy = view.cy;
  for (int i = 0; i < 3; ++i) r.cam_pos[i] = view.position_W[i];
  // optical frame axes in MuJoCo camera terms: x_O = x_M, y_O = -y_M, z_O = -z_M
  Eigen::Matrix3d R_WO;
  R_WO.col(0) = view.R_WM.col(0);
  R_WO.col(1) = -view.R_WM.col(1);
  R_WO.col(2) = -view.R_WM.col(2);
  const Eigen::Quaterniond q(R_WO);
  r.cam_quat_wxyz[0] = q.w();
  r.cam_quat_wxyz[1] = q.x();
  r.cam_quat_wxyz[2] = q.y();
  r.cam_quat_wxyz[3] = q.z();
  r.people = people;
  return r;
}

nlohmann::json ToJson(const FrameRecord& r) {
  nlohmann::json people = nlohmann::json::array();
  for (const auto& p : r.people) {
    people.push_back(
        {{"id", p.id},
         {"full", {p.full_box.x1, p.full_box.y1, p.full_box.x2, p.full_box.y2}},
         {"visible", {p.visible_box.x1, p.visible_box.y1, p.visible_box.x2, p.visible_box.y2}},
         {"visible_pixels", p.visible_pixels},
         {"visibility", p.visibility},
         {"occluder", OccluderName(p.occluder)},
         {"occluder_id", p.occluder_person},
         {"occ_person", p.occluded_by_person},
         {"occ_scene", p.occluded_by_scene},
         {"truncated", p.truncated},
         {"distance", p.distance_m},
         {"pose", PoseStateName(p.pose)},
         {"appearance",
          {{"measured", p.appearance.measured},
           {"luminance", p.appearance.luminance},
           {"background_luminance", p.appearance.background_luminance},
           {"contrast", p.appearance.contrast},
           {"noise", p.appearance.noise}}}});
  }
  return {{"frame", r.frame},
          {"time", r.time_s},
          {"lighting", r.lighting},
          {"K", {r.fx, r.fy, r.cx, r.cy}},
          {"cam_pos", {r.cam_pos[0], r.cam_pos[1], r.cam_pos[2]}},
          {"cam_quat",
           {r.cam_quat_wxyz[0], r.cam_quat_wxyz[1], r.cam_quat_wxyz[2], r.cam_quat_wxyz[3]}},
          {"people", people}};
}

FrameRecord FrameRecordFromJson(const nlohmann::json& j) {
  FrameRecord r;
  r.frame = j.at("frame").get<int>();
  r.time_s = j.at("time").get<double>();
  r.lighting = j.at("lighting").get<double>();
  const auto& k = j.at("K");
  r.fx = k.at(0);
  r.fy = k.at(1);
  r.cx = k.at(2);
  r.cy = k.at(3);
  for (int i = 0; i < 3; ++i) r.cam_pos[i] = j.at("cam_pos").at(i);
  for (int i = 0; i < 4; ++i) r.cam_quat_wxyz[i] = j.at("cam_quat").at(i);
  for (const auto& p : j.at("people")) {
    PersonTruth t;
    t.id = p.at("id");
    const auto& f = p.at("full");
    t.full_box = PixelBox{f.at(0), f.at(1), f.at(2), f.at(3)};
    const auto& v = p.at("visible");
    t.visible_box = PixelBox{v.at(0), v.at(1), v.at(2), v.at(3)};
    t.visible_pixels = p.at("visible_pixels");
    t.visibility = p.at("visibility");
    t.occluder = OccluderFromName(p.at("occluder").get<std::string>());
    t.occluder_person = p.at("occluder_id");
    t.occluded_by_person = p.at("occ_person");
    t.occluded_by_scene = p.at("occ_scene");
    t.truncated = p.at("truncated");
    t.distance_m = p.at("distance");
    t.pose = PoseFromName(p.at("pose").get<std::string>());
    // a log written before the image appearance existed throws here: Resume renders again
    const auto& a = p.at("appearance");
    t.appearance.measured = a.at("measured");
    t.appearance.luminance = a.at("luminance");
    t.appearance.background_luminance = a.at("background_luminance");
    t.appearance.contrast = a.at("contrast");
    t.appearance.noise = a.at("noise");
    r.people.push_back(t);
  }
  return r;
}

}  // namespace ldt::sim
