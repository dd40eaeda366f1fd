#include "robot/mjcf_writer.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <string>

#include "robot/base_motion.h"
#include "robot/robot_model.h"

namespace ldt::robot {
namespace {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// compiles an MJCF document from memory through a virtual file system; fails the test on error
ModelPtr LoadFromString(const std::string& xml) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "robot_test.xml";
  EXPECT_EQ(mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())), 0);
  const int index = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  char error[1000] = "";
  ModelPtr model(mj_loadXML(name, vfs.get(), error, sizeof(error)));
  mj_deleteVFS(vfs.get());
  EXPECT_NE(model, nullptr) << error << "\n" << xml;
  EXPECT_STREQ(error, "") << xml;
  return model;
}

// the robot body inside a minimal world (with a floor plane unless with_floor is false)
std::string WorldWithRobot(const std::string& body, bool with_floor = true) {
  return std::string("<mujoco model=\"robot_test\">\n<worldbody>\n") +
         (with_floor ? "<geom name=\"floor\" type=\"plane\" size=\"10 10 0.1\"/>\n" : "") + body +
         "</worldbody>\n</mujoco>\n";
}

class MjcfWriterTest : public ::testing::Test {
 protected:
  RobotModel robot_ = LoadDefaultRobotModel();
};

TEST_F(MjcfWriterTest, BodyTreeLoadsWithOneMocapRootAndFourCameras) {
  const std::string body = RobotBodyMjcf(robot_, "robot/");
  ModelPtr model = LoadFromString(WorldWithRobot(body));
  ASSERT_NE(model, nullptr);
  EXPECT_EQ(model->nmocap, 1);
  EXPECT_EQ(model->ncam, 4);
  EXPECT_EQ(model->nq, 0);
  const int root = mj_name2id(model.get(), mjOBJ_BODY, "robot/base");
  ASSERT_GE(root, 0);
  EXPECT_EQ(model->body_mocapid[root], 0);
  EXPECT_GE(mj_name2id(model.get(), mjOBJ_BODY, "robot/head_link"), 0);
  // every robot geom in the robot group, without contacts; the floor is not
  int robot_geoms = 0;
  for (int g = 0; g < model->ngeom; ++g) {
    const std::string name = mj_id2name(model.get(), mjOBJ_GEOM, g);
    if (name == "floor") {
      EXPECT_NE(model->geom_group[g], kRobotGeomGroup);
      continue;
    }
    ++robot_geoms;
    EXPECT_EQ(model->geom_group[g], kRobotGeomGroup) << name;
    EXPECT_EQ(model->geom_contype[g], 0) << name;
    EXPECT_EQ(model->geom_conaffinity[g], 0) << name;
  }
  EXPECT_EQ(robot_geoms, 11);  // base 4, mast 1, head 2, camera housings 4
  // URDF material colour on the base geom
  const int base_geom = mj_name2id(model.get(), mjOBJ_GEOM, "robot/base_link_visual0");
  ASSERT_GE(base_geom, 0);
  EXPECT_NEAR(model->geom_rgba[4 * base_geom + 0], 0.25f, 1e-6);
  EXPECT_NEAR(model->geom_rgba[4 * base_geom + 2], 0.30f, 1e-6);
}

TEST_F(MjcfWriterTest, CamerasMatchTheLoaderExtrinsicsAfterForward) {
  ModelPtr model = LoadFromString(WorldWithRobot(RobotBodyMjcf(robot_, "")));
  ASSERT_NE(model, nullptr);
  DataPtr data(mj_makeData(model.get()));
  const BasePose2D base = {1.5, -0.5, 0.7};
  const Eigen::Isometry3d X_WB = BasePoseToIsometry(base);
  // the simulator's per-frame write: mocap pose of the root
  const Eigen::Quaterniond q_WB(X_WB.rotation());
  data->mocap_pos[0] = base.x;
  data->mocap_pos[1] = base.y;
  data->mocap_pos[2] = 0.0;
  data->mocap_quat[0] = q_WB.w();
  data->mocap_quat[1] = q_WB.x();
  data->mocap_quat[2] = q_WB.y();
  data->mocap_quat[3] = q_WB.z();
  mj_forward(model.get(), data.get());
  for (const CameraSpec& camera : robot_.cameras) {
    SCOPED_TRACE(camera.name);
    const int id = mj_name2id(model.get(), mjOBJ_CAMERA, camera.name.c_str());
    ASSERT_GE(id, 0);
    const Eigen::Isometry3d X_WC = X_WB * camera.X_BC;
    const Eigen::Vector3d position(data->cam_xpos + 3 * id);
    EXPECT_LT((position - X_WC.translation()).norm(), 1e-6);
    // cam_xmat is row-major R_WM; MuJoCo looks along -z_M, image up is +y_M
    const mjtNum* R = data->cam_xmat + 9 * id;
    const Eigen::Vector3d look(-R[2], -R[5], -R[8]);
    const Eigen::Vector3d up(R[1], R[4], R[7]);
    EXPECT_LT((look - X_WC.linear().col(0)).norm(), 1e-6);
    EXPECT_LT((up - X_WC.linear().col(2)).norm(), 1e-6);
    EXPECT_NEAR(model->cam_fovy[id], camera.fovy_deg, 1e-9);
  }
}

TEST_F(MjcfWriterTest, CamerasSitOutsideTheHead) {
  // no floor: mj_ray always tests planes, whatever their group
  ModelPtr model = LoadFromString(WorldWithRobot(RobotBodyMjcf(robot_, ""), false));
  ASSERT_NE(model, nullptr);
  DataPtr data(mj_makeData(model.get()));
  mj_forward(model.get(), data.get());
  // a ray along each camera's optical axis hits no robot geom (the robot does not fill the view)
  mjtByte groups[mjNGROUP] = {0};
  groups[kRobotGeomGroup] = 1;
  for (int id = 0; id < model->ncam; ++id) {
    const mjtNum* R = data->cam_xmat + 9 * id;
    for (double du : {-0.9, 0.0, 0.9}) {
      for (double dv : {-0.9, 0.0, 0.9}) {
        // a direction inside the field of view: -z_M + du tan(hfov/2) x_M + dv tan(vfov/2) y_M
        const double tx = du * 1.0, ty = dv * 0.75;
        mjtNum dir[3];
        for (int k = 0; k < 3; ++k) dir[k] = -R[3 * k + 2] + tx * R[3 * k + 0] + ty * R[3 * k + 1];
        int geom = -1;
        const mjtNum distance =
            mj_ray(model.get(), data.get(), data->cam_xpos + 3 * id, dir, groups, 1, -1, &geom);
        EXPECT_EQ(geom, -1) << "camera " << mj_id2name(model.get(), mjOBJ_CAMERA, id)
                            << " sees geom "
                            << (geom >= 0 ? mj_id2name(model.get(), mjOBJ_GEOM, geom) : "")
                            << " at " << distance << " m (du " << du << ", dv " << dv << ")";
      }
    }
  }
}

TEST_F(MjcfWriterTest, MeshVisualsAreSkippedWithAComment) {
  const std::string urdf =
      "<robot name=\"meshy\"><link name=\"base\"><visual><geometry><mesh filename=\"shell.stl\"/>"
      "</geometry></visual><visual><geometry><sphere radius=\"0.1\"/></geometry></visual></link>"
      "</robot>";
  const RobotModel robot = LoadRobotModel(urdf, "meshy.urdf");
  const std::string body = RobotBodyMjcf(robot, "m_");
  EXPECT_NE(body.find("<!-- link base visual 0: mesh shell.stl skipped"), std::string::npos)
      << body;
  ModelPtr model = LoadFromString(WorldWithRobot(body));
  ASSERT_NE(model, nullptr);
  EXPECT_EQ(model->ngeom, 2);  // floor + sphere
  EXPECT_GE(mj_name2id(model.get(), mjOBJ_GEOM, "m_base_visual1"), 0);
  EXPECT_EQ(RobotRootBodyName("m_"), "m_base");
}

}  // namespace
}  // namespace ldt::robot
