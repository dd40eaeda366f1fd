#pragma once
// The builders behind BuildScene, one per scene file (scenes/<name>_scene.cpp).
#include "scenes/scene.h"

namespace ldt::scenes {

/// A 20 m x 2.8 m hallway along x (x in [-10, 10], y in [-1.4, 1.4]) with doors and two alcoves.
SceneDescription BuildCorridorScene(const SceneOptions& options);
/// The corridor with dim, partly failed ceiling lights and darker walls (poor illumination).
SceneDescription BuildDarkHallwayScene(const SceneOptions& options);
/// A 10 m x 8 m room (x in [-5, 5], y in [-4, 4]) with tables, chairs, a whiteboard and shelves.
SceneDescription BuildFurnitureRoomScene(const SceneOptions& options);
/// A 14 m x 12 m lobby with an entrance, a reception desk, benches, and a corridor leaving east.
SceneDescription BuildLobbyScene(const SceneOptions& options);
/// A 16 m x 12 m poster hall with seeded poster boards, presenter spots and an entrance.
SceneDescription BuildPosterRoomScene(const SceneOptions& options);
/// An 18 m x 12 m conference floor: round tables with chairs, long tables with laptops, monitors.
SceneDescription BuildConferenceFloorScene(const SceneOptions& options);
/// A 12 m x 10 m open-plan office: desks in partitioned pods, chairs, a meeting table, shelves.
SceneDescription BuildOfficeScene(const SceneOptions& options);

}  // namespace ldt::scenes
