#include "scenes/furniture.h"

#include <cmath>

#include "common/math_constants.h"

namespace ldt::scenes {
namespace {

// a point given in an object's frame (origin (x, y), heading yaw), in world coordinates
struct Local {
  double x, y, yaw;
  double Wx(double lx, double ly) const { return x + std::cos(yaw) * lx - std::sin(yaw) * ly; }
  double Wy(double lx, double ly) const { return y + std::sin(yaw) * lx + std::cos(yaw) * ly; }
};

Footprint MakeFootprint(double x, double y, double yaw, double half_length, double half_width,
                        double height, const std::string& kind) {
  Footprint f;
  f.center_x = x;
  f.center_y = y;
  f.yaw = yaw;
  f.half_length = half_length;
  f.half_width = half_width;
  f.height = height;
  f.kind = kind;
  return f;
}

}  // namespace

int AddTable(SceneBuilder& b, double x, double y, double yaw, double length, double width,
             double height, const std::string& material) {
  const std::string name = b.NextName("table");
  const Local frame{x, y, yaw};
  const double top = 0.025;
  b.AddBox(name + "_top", x, y, height - top, length / 2, width / 2, top, yaw, material);
  const double leg = 0.03, inset = 0.08;
  int k = 0;
  for (double sx : {-1.0, 1.0}) {
    for (double sy : {-1.0, 1.0}) {
      const double lx = sx * (length / 2 - inset), ly = sy * (width / 2 - inset);
      b.AddBox(name + "_leg" + std::to_string(k++), frame.Wx(lx, ly), frame.Wy(lx, ly),
               (height - 2 * top) / 2, leg, leg, (height - 2 * top) / 2, yaw, material::kMetal);
    }
  }
  return b.AddObstacle(MakeFootprint(x, y, yaw, length / 2, width / 2, height, "table"));
}

int AddRoundTable(SceneBuilder& b, double x, double y, double radius, double height,
                  const std::string& material) {
  const std::string name = b.NextName("table");
  b.AddCylinder(name + "_top", x, y, height - 0.025, radius, 0.025, material);
  b.AddCylinder(name + "_post", x, y, (height - 0.05) / 2, 0.06, (height - 0.05) / 2,
                material::kMetal);
  // a round top's footprint: the square inscribed between the circle and its bounding box
  const double half = radius * 0.9;
  return b.AddObstacle(MakeFootprint(x, y, 0.0, half, half, height, "table"));
}

int AddChair(SceneBuilder& b, double x, double y, double yaw, const std::string& fabric) {
  const std::string name = b.NextName("chair");
  const Local frame{x, y, yaw};
  const double seat_h = 0.46;
  // seat and back (the back sits behind the seated person, at local -x)
  b.AddBox(name + "_seat", x, y, seat_h - 0.04, 0.23, 0.23, 0.04, yaw, fabric);
  b.AddBox(name + "_back", frame.Wx(-0.22, 0), frame.Wy(-0.22, 0), seat_h + 0.28, 0.03, 0.22, 0.26,
           yaw, fabric);
  b.AddCylinder(name + "_post", x, y, (seat_h - 0.08) / 2 + 0.03, 0.025, (seat_h - 0.08) / 2,
                material::kMetal);
  b.AddCylinder(name + "_base", x, y, 0.02, 0.26, 0.02, material::kMetal);
  Seat seat;
  seat.x = x;
  seat.y = y;
  seat.yaw = yaw;
  seat.height = seat_h;
  seat.obstacle_index = b.AddObstacle(MakeFootprint(x, y, yaw, 0.25, 0.25, seat_h + 0.54, "chair"));
  return b.AddSeat(seat);
}

void AddBench(SceneBuilder& b, double x, double y, double yaw, double length, int seats) {
  const std::string name = b.NextName("bench");
  const Local frame{x, y, yaw};
  const double seat_h = 0.45;
  b.AddBox(name + "_seat", x, y, seat_h - 0.03, length / 2, 0.22, 0.03, yaw, material::kWood);
  for (int k = 0; k < 2; ++k) {
    const double lx = (k == 0 ? -1 : 1) * (length / 2 - 0.1);
    b.AddBox(name + "_leg" + std::to_string(k), frame.Wx(lx, 0), frame.Wy(lx, 0),
             (seat_h - 0.06) / 2, 0.03, 0.2, (seat_h - 0.06) / 2, yaw, material::kMetal);
  }
  const int obstacle = b.AddObstacle(MakeFootprint(x, y, yaw, length / 2, 0.22, seat_h, "bench"));
  for (int k = 0; k < seats; ++k) {
    const double lx = -length / 2 + length * (k + 0.5) / seats;
    Seat seat;
    seat.x = frame.Wx(lx, 0);
    seat.y = frame.Wy(lx, 0);
    seat.yaw = yaw + kPi / 2;
    seat.height = seat_h;
    seat.obstacle_index = obstacle;
    b.AddSeat(seat);
  }
}

void AddWhiteboard(SceneBuilder& b, double x, double y, double yaw, double width) {
  const std::string name = b.NextName("board");
  const Local frame{x, y, yaw};
  b.AddBox(name + "_panel", x, y, 1.4, width / 2, 0.02, 0.6, yaw, material::kWhiteboard);
  for (int k = 0; k < 2; ++k) {
    const double lx = (k == 0 ? -1 : 1) * (width / 2 - 0.05);
    b.AddBox(name + "_leg" + std::to_string(k), frame.Wx(lx, 0), frame.Wy(lx, 0), 0.4, 0.03, 0.25,
             0.4, yaw, material::kMetal);
  }
  b.AddObstacle(MakeFootprint(x, y, yaw, width / 2, 0.25, 2.0, "board"));
}

void AddShelf(SceneBuilder& b, double x, double y, double yaw, double length, double depth,
              double height, int levels) {
  const std::string name = b.NextName("shelf");
  b.AddBox(name + "_body", x, y, height / 2, length / 2, depth / 2, height / 2, yaw,
           material::kWoodDark);
  // lighter shelf boards protruding slightly at the front face
  const Local frame{x, y, yaw};
  for (int k = 0; k < levels; ++k) {
    const double z = height * (k + 0.5) / levels;
    b.AddBox(name + "_books" + std::to_string(k), frame.Wx(0, depth / 2), frame.Wy(0, depth / 2), z,
             length / 2 - 0.05, 0.02, height / (3.0 * levels), yaw,
             k % 2 == 0 ? material::kFabricRed : material::kFabricBlue);
  }
  b.AddObstacle(MakeFootprint(x, y, yaw, length / 2, depth / 2 + 0.02, height, "shelf"));
}

int AddDesk(SceneBuilder& b, double x, double y, double yaw, double length, double depth) {
  const std::string name = b.NextName("desk");
  const Local frame{x, y, yaw};
  const double height = 0.74;
  b.AddBox(name + "_top", x, y, height - 0.02, length / 2, depth / 2, 0.02, yaw, material::kWood);
  for (int k = 0; k < 2; ++k) {
    const double lx = (k == 0 ? -1 : 1) * (length / 2 - 0.02);
    b.AddBox(name + "_side" + std::to_string(k), frame.Wx(lx, 0), frame.Wy(lx, 0),
             (height - 0.04) / 2, 0.02, depth / 2 - 0.02, (height - 0.04) / 2, yaw,
             material::kWood);
  }
  return b.AddObstacle(MakeFootprint(x, y, yaw, length / 2, depth / 2, height, "desk"));
}

void AddPartition(SceneBuilder& b, double x, double y, double yaw, double length, double height) {
  b.AddBox(b.NextName("partition"), x, y, height / 2, length / 2, 0.025, height / 2, yaw,
           material::kPartition);
  b.AddObstacle(MakeFootprint(x, y, yaw, length / 2, 0.025, height, "partition"));
}

void AddMonitor(SceneBuilder& b, double x, double y, double surface_z, double yaw) {
  const std::string name = b.NextName("monitor");
  // the screen's wide side runs across the facing direction
  b.AddBox(name + "_screen", x, y, surface_z + 0.36, 0.015, 0.28, 0.17, yaw, material::kScreen);
  b.AddBox(name + "_stand", x, y, surface_z + 0.1, 0.08, 0.03, 0.1, yaw, material::kMetal);
}

void AddLaptop(SceneBuilder& b, double x, double y, double surface_z, double yaw) {
  const std::string name = b.NextName("laptop");
  const Local frame{x, y, yaw};
  b.AddBox(name + "_base", x, y, surface_z + 0.01, 0.12, 0.17, 0.01, yaw, material::kMetal);
  // the screen stands upright at the base's back edge (local -x), facing +x
  b.AddBox(name + "_screen", frame.Wx(-0.12, 0), frame.Wy(-0.12, 0), surface_z + 0.12, 0.008, 0.17,
           0.11, yaw, material::kScreen);
}

void AddPlant(SceneBuilder& b, double x, double y) {
  const std::string name = b.NextName("plant");
  b.AddCylinder(name + "_pot", x, y, 0.2, 0.2, 0.2, material::kWoodDark);
  b.AddCylinder(name + "_leaves", x, y, 0.95, 0.32, 0.55, material::kPlant);
  b.AddObstacle(MakeFootprint(x, y, 0.0, 0.3, 0.3, 1.5, "plant"));
}

void AddPillar(SceneBuilder& b, double x, double y, double half_size, double height) {
  b.AddBox(b.NextName("pillar"), x, y, height / 2, half_size, half_size, height / 2, 0.0,
           material::kWallGrey);
  b.AddObstacle(MakeFootprint(x, y, 0.0, half_size, half_size, height, "pillar"));
}

void AddDoorLeaf(SceneBuilder& b, double x, double y, double yaw, double width) {
  const std::string name = b.NextName("door");
  b.AddBox(name + "_leaf", x, y, 1.05, width / 2, 0.015, 1.05, yaw, material::kDoor);
}

}  // namespace ldt::scenes
