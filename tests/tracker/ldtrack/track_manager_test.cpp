// Track-management rules (paper eq. 4-5, TrackFormer) on scripted per-frame outputs.
#include <gtest/gtest.h>

#include "common/error.h"
#include "tracker/ldtrack/track_manager.h"

namespace ldt::tracker::ldtrack {
namespace {

QueryOutput Out(double left, double score, float tag = 0.0f) {
  return QueryOutput{Box{left, 10.0, 20.0, 50.0}, score, {tag}};
}

// a query output on a far person, 12 x 34 px, at `left`
QueryOutput Far(double left, double score, float tag = 0.0f) {
  return QueryOutput{Box{left, 50.0, 12.0, 34.0}, score, {tag}};
}

// track outputs for every live query, all with the given score at their current box
FrameOutputs TracksAt(const TrackManager& m, double score) {
  FrameOutputs f;
  for (const TrackQuery& q : m.Queries()) f.tracks.push_back({q.box, score, q.embedding});
  return f;
}

// TracksAt(m, score), except that the track with id `id` scores `id_score`
FrameOutputs TracksAtExcept(const TrackManager& m, double score, int id, double id_score) {
  FrameOutputs f = TracksAt(m, score);
  for (size_t i = 0; i < f.tracks.size(); ++i) {
    if (m.Queries()[i].id == id) f.tracks[i].score = id_score;
  }
  return f;
}

TrackManagementConfig Config(int n_reid = 2) {
  TrackManagementConfig c;
  c.sigma_cls = 0.4;
  c.sigma_iou = 0.9;
  c.n_reid = n_reid;
  return c;
}

// Config() with detection support: a track unsupported for 2 frames becomes inactive
TrackManagementConfig SupportConfig() {
  TrackManagementConfig c = Config(/*n_reid=*/2);
  c.support_iou = 0.5;
  c.support_frames = 2;
  return c;
}

// two tracks, ids 1 and 2, born 200 px apart; both reported
void BirthTwoTracks(TrackManager* m) {
  FrameOutputs f;
  f.boxes = {Out(0, 0.9), Out(200, 0.9)};
  ASSERT_EQ(m->Step(f).size(), 2u);
}

TEST(TrackManager, NewTracksComeFromBoxQueriesAboveSigmaCls) {
  TrackManager m(Config());
  FrameOutputs f;
  f.boxes = {Out(0, 0.9, 1.0f), Out(100, 0.39), Out(200, 0.41, 2.0f), Out(300, 0.4)};
  const auto tracks = m.Step(f);
  ASSERT_EQ(tracks.size(), 2u);
  EXPECT_EQ(tracks[0].id, 1);
  EXPECT_DOUBLE_EQ(tracks[0].box.left, 0.0);
  EXPECT_EQ(tracks[1].id, 2);
  EXPECT_DOUBLE_EQ(tracks[1].box.left, 200.0);
  ASSERT_EQ(m.Queries().size(), 2u);
  EXPECT_EQ(m.Queries()[1].embedding, std::vector<float>{2.0f});
}

TEST(TrackManager, TracksKeepTheirIdsAndFollowTheirQueries) {
  TrackManager m(Config());
  FrameOutputs f;
  f.boxes = {Out(0, 0.9), Out(200, 0.8)};
  m.Step(f);
  FrameOutputs g;
  g.tracks = {Out(5, 0.7, 7.0f), Out(205, 0.6, 8.0f)};
  g.boxes = {Out(6, 0.95), Out(500, 0.2)};  // duplicate of track 1 (IoU 19/21 >= 0.9): suppressed
  const auto tracks = m.Step(g);
  ASSERT_EQ(tracks.size(), 2u);
  EXPECT_EQ(tracks[0].id, 1);
  EXPECT_DOUBLE_EQ(tracks[0].box.left, 5.0);
  EXPECT_DOUBLE_EQ(tracks[0].score, 0.7);
  EXPECT_EQ(tracks[1].id, 2);
  EXPECT_EQ(m.Queries()[0].embedding, std::vector<float>{7.0f});
}

TEST(TrackManager, NewBoxOverlappingBelowSigmaIouStartsATrack) {
  TrackManager m(Config());
  FrameOutputs f;
  f.boxes = {Out(0, 0.9)};
  m.Step(f);
  FrameOutputs g = TracksAt(m, 0.9);
  g.boxes = {Out(3, 0.95)};  // IoU = 17 / 23 = 0.74 < 0.9
  EXPECT_EQ(m.Step(g).size(), 2u);
}

TEST(TrackManager, DeactivatesBelowSigmaClsAndReactivatesWithinNReid) {
  TrackManager m(Config(2));
  FrameOutputs f;
  f.boxes = {Out(0, 0.9, 1.0f)};
  m.Step(f);
  // occluded: score 0.3 < sigma_cls -> inactive, kept as a query with its last box and embedding
  FrameOutputs g;
  g.tracks = {Out(50, 0.3, 9.0f)};
  EXPECT_TRUE(m.Step(g).empty());
  ASSERT_EQ(m.Queries().size(), 1u);
  EXPECT_FALSE(m.Queries()[0].active);
  EXPECT_DOUBLE_EQ(m.Queries()[0].box.left, 0.0);
  EXPECT_EQ(m.Queries()[0].embedding, std::vector<float>{1.0f});
  EXPECT_TRUE(m.Step(TracksAt(m, 0.1)).empty());  // second inactive frame
  // reappears: score > sigma_cls reactivates the same id
  FrameOutputs h;
  h.tracks = {Out(8, 0.6)};
  const auto tracks = m.Step(h);
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_EQ(tracks[0].id, 1);
  EXPECT_DOUBLE_EQ(tracks[0].box.left, 8.0);
}

TEST(TrackManager, RemovesTracksInactiveForMoreThanNReidFrames) {
  TrackManager m(Config(2));
  FrameOutputs f;
  f.boxes = {Out(0, 0.9)};
  m.Step(f);
  m.Step(TracksAt(m, 0.1));  // inactive 1
  m.Step(TracksAt(m, 0.1));  // inactive 2
  EXPECT_EQ(m.Queries().size(), 1u);
  m.Step(TracksAt(m, 0.1));  // inactive 3 > n_reid: removed
  EXPECT_TRUE(m.Queries().empty());
  // the person comes back as a new identity
  FrameOutputs g;
  g.boxes = {Out(0, 0.9)};
  const auto tracks = m.Step(g);
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_EQ(tracks[0].id, 2);
}

// the camera's motion moves every live track, active and inactive, before the next queries (a
// camera turning left moves the people 40 px right); the box sizes stay
TEST(TrackManager, CompensateMotionMovesActiveAndInactiveTracks) {
  TrackManager m(Config(2));
  BirthTwoTracks(&m);
  FrameOutputs g = TracksAtExcept(m, 0.9, 2, 0.1);  // track 2 turns inactive
  ASSERT_EQ(m.Step(g).size(), 1u);
  ASSERT_FALSE(m.Queries()[1].active);
  ImageMotion shift;
  shift.h = {1, 0, 40, 0, 1, 0, 0, 0, 1};
  m.CompensateMotion(shift, 640, 480);
  ASSERT_EQ(m.Queries().size(), 2u);
  EXPECT_DOUBLE_EQ(m.Queries()[0].box.left, 40.0);
  EXPECT_DOUBLE_EQ(m.Queries()[1].box.left, 240.0);
  EXPECT_DOUBLE_EQ(m.Queries()[0].box.width, 20.0);
  EXPECT_FALSE(m.Queries()[1].active);
  m.CompensateMotion(ImageMotion{}, 640, 480);  // the identity changes nothing
  EXPECT_DOUBLE_EQ(m.Queries()[1].box.left, 240.0);
}

// motion_exit: a camera turning right moves the people left; the track moved mostly out of the
// 640 px frame is forgotten (active or not), the one still inside keeps its box; at 0 none goes
TEST(TrackManager, CompensateMotionForgetsTracksMovedOutOfTheFrame) {
  TrackManagementConfig c = Config(2);
  c.motion_exit = 0.5;
  TrackManager m(c);
  BirthTwoTracks(&m);  // boxes at left 0 and 200, 20 px wide
  ImageMotion shift;
  shift.h = {1, 0, -15, 0, 1, 0, 0, 0, 1};  // the first box keeps 5 of its 20 px inside
  m.CompensateMotion(shift, 640, 480);
  ASSERT_EQ(m.Queries().size(), 1u);
  EXPECT_EQ(m.Queries()[0].id, 2);
  EXPECT_DOUBLE_EQ(m.Queries()[0].box.left, 185.0);
  const auto tracks = m.Step(TracksAt(m, 0.9));
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_EQ(tracks[0].id, 2);

  TrackManager keep(Config(2));  // motion_exit 0: off
  BirthTwoTracks(&keep);
  keep.CompensateMotion(shift, 640, 480);
  EXPECT_EQ(keep.Queries().size(), 2u);
}

TEST(TrackManager, NReidZeroRemovesAtOnce) {
  TrackManager m(Config(0));
  FrameOutputs f;
  f.boxes = {Out(0, 0.9)};
  m.Step(f);
  m.Step(TracksAt(m, 0.2));
  EXPECT_TRUE(m.Queries().empty());
}

// with active_first 0 and 1: two active tracks suppress each other by score either way
TEST(TrackManager, NmsAtSigmaIouDeactivatesTheWeakerTrack) {
  for (int active_first : {0, 1}) {
    SCOPED_TRACE(active_first);
    TrackManagementConfig c = Config();
    c.active_first = active_first;
    TrackManager m(c);
    FrameOutputs f;
    f.boxes = {Out(0, 0.9), Out(100, 0.8)};
    m.Step(f);
    FrameOutputs g;
    g.tracks = {Out(101, 0.5), Out(100, 0.8)};  // track 1 moves onto track 2: IoU = 19/21 >= 0.9
    const auto tracks = m.Step(g);
    ASSERT_EQ(tracks.size(), 1u);
    EXPECT_EQ(tracks[0].id, 2);
    EXPECT_FALSE(m.Queries()[0].active);
    // below sigma_iou both stay
    FrameOutputs h;
    h.tracks = {Out(0, 0.7), Out(100, 0.8)};
    EXPECT_EQ(m.Step(h).size(), 2u);
  }
}

TEST(TrackManager, NewBoxesSuppressEachOther) {
  TrackManager m(Config());
  FrameOutputs f;
  f.boxes = {Out(1, 0.7), Out(0, 0.9)};  // IoU 19/21 >= 0.9: the higher score wins
  const auto tracks = m.Step(f);
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_DOUBLE_EQ(tracks[0].box.left, 0.0);
}

TEST(TrackManager, InactiveTracksDoNotSuppressNewBoxes) {
  TrackManager m(Config(5));
  FrameOutputs f;
  f.boxes = {Out(0, 0.9)};
  m.Step(f);
  FrameOutputs g = TracksAt(m, 0.1);
  g.boxes = {Out(0, 0.9)};
  const auto tracks = m.Step(g);
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_EQ(tracks[0].id, 2);
}

TEST(TrackManager, WrongNumberOfTrackOutputsIsAnInternalError) {
  TrackManager m(Config());
  FrameOutputs f;
  f.tracks = {Out(0, 0.9)};
  EXPECT_THROW(m.Step(f), InternalError);
  m.Reset();
  FrameOutputs g;
  g.boxes = {Out(0, 0.9)};
  EXPECT_EQ(m.Step(g)[0].id, 1);
}

TEST(TrackManager, BirthThresholdAboveSigmaClsStartsOnlyConfidentTracks) {
  TrackManagementConfig c = Config();
  c.sigma_birth = 0.6;
  TrackManager m(c);
  FrameOutputs f;
  f.boxes = {Out(0, 0.9), Out(100, 0.5), Out(200, 0.61)};
  const auto tracks = m.Step(f);
  ASSERT_EQ(tracks.size(), 2u);
  EXPECT_DOUBLE_EQ(tracks[0].box.left, 0.0);
  EXPECT_DOUBLE_EQ(tracks[1].box.left, 200.0);
  // a live track still needs only sigma_cls to stay active
  const auto next = m.Step(TracksAt(m, 0.45));
  EXPECT_EQ(next.size(), 2u);
}

TEST(TrackManager, TentativeTracksAreReportedOnlyAfterBirthFramesAndDroppedWhenLostEarly) {
  TrackManagementConfig c = Config();
  c.birth_frames = 3;
  TrackManager m(c);
  FrameOutputs f;
  f.boxes = {Out(0, 0.9), Out(200, 0.8)};
  EXPECT_TRUE(m.Step(f).empty()) << "tentative in its first frame";
  ASSERT_EQ(m.Queries().size(), 2u) << "tentative tracks are still fed back as track queries";
  FrameOutputs g = TracksAt(m, 0.7);
  g.tracks[1].score = 0.1;  // the second one turns inactive before its confirmation: dropped
  EXPECT_TRUE(m.Step(g).empty());
  ASSERT_EQ(m.Queries().size(), 1u);
  const auto third = m.Step(TracksAt(m, 0.7));
  ASSERT_EQ(third.size(), 1u) << "active in 3 consecutive frames: confirmed";
  EXPECT_EQ(third[0].id, 1);
  // once confirmed, it follows the paper's rules again: inactive, then kept for n_reid frames
  EXPECT_TRUE(m.Step(TracksAt(m, 0.1)).empty());
  EXPECT_EQ(m.Queries().size(), 1u);
  const auto back = m.Step(TracksAt(m, 0.8));
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].id, 1);
}

TEST(TrackManager, DefaultBirthRuleIsThePapers) {
  const TrackManagementConfig c;
  EXPECT_EQ(c.sigma_birth, 0.0);
  EXPECT_EQ(c.birth_frames, 1);
}

TEST(TrackManager, TracksKeepTheirImageVelocityForTheReferenceBox) {
  TrackManager m(Config(/*n_reid=*/3));
  FrameOutputs f;
  f.boxes = {Out(100, 0.9)};
  m.Step(f);  // born at left 100
  for (double left : {104.0, 108.0}) {
    FrameOutputs g;
    g.tracks = {Out(left, 0.9)};
    m.Step(g);
  }
  const TrackQuery& q = m.Queries()[0];
  // EMA of +4 px/frame from 0: 2, then 3
  EXPECT_DOUBLE_EQ(q.vx, 3.0);
  EXPECT_DOUBLE_EQ(q.vy, 0.0);
  EXPECT_DOUBLE_EQ(ReferenceBox(q, 0.0).left, 108.0);  // the paper's rule: the last box
  EXPECT_DOUBLE_EQ(ReferenceBox(q, 1.0).left, 111.0);
  EXPECT_DOUBLE_EQ(ReferenceBox(q, 0.5).left, 109.5);
  EXPECT_DOUBLE_EQ(ReferenceBox(q, 1.0).width, q.box.width);
  // lost for two frames, it coasts: the reference leads by three frames of motion
  for (int k = 0; k < 2; ++k) m.Step(TracksAt(m, 0.1));
  EXPECT_FALSE(m.Queries()[0].active);
  EXPECT_DOUBLE_EQ(ReferenceBox(m.Queries()[0], 1.0).left, 108.0 + 3 * 3.0);
  // found 12 px on, three frames after its last box: 4 px/frame enters the EMA
  FrameOutputs back;
  back.tracks = {Out(120, 0.9)};
  m.Step(back);
  EXPECT_DOUBLE_EQ(m.Queries()[0].vx, 0.5 * 3.0 + 0.5 * 4.0);
}

// Boxes 20 px wide: a shift of d px gives IoU (20 - d) / (20 + d).
TrackManagementConfig Associating(double adopt_iou, double reid_iou) {
  TrackManagementConfig c = Config();
  c.adopt_iou = adopt_iou;
  c.reid_iou = reid_iou;
  return c;
}

// A manager with one track (id 1) born on a box query at `left`.
TrackManager WithOneTrackAt(double left, const TrackManagementConfig& config) {
  TrackManager m(config);
  FrameOutputs f;
  f.boxes = {Out(left, 0.9, 1.0f)};
  m.Step(f);
  return m;
}

TEST(TrackManager, TrackBoxAssociationIsOffByDefault) {
  const TrackManagementConfig c;
  EXPECT_EQ(c.adopt_iou, 0.0);
  EXPECT_EQ(c.reid_iou, 0.0);
  // a lagging track and the box query on its person (IoU 12 / 28) give two tracks, as in the paper
  TrackManager m = WithOneTrackAt(0, Config());
  FrameOutputs g;
  g.tracks = {Out(0, 0.7)};
  g.boxes = {Out(8, 0.9)};
  EXPECT_EQ(m.Step(g).size(), 2u);
}

TEST(TrackManager, ActiveTrackAdoptsTheBoxQueryItOverlapsAndKeepsItsEmbedding) {
  TrackManager m = WithOneTrackAt(0, Associating(0.3, 0.0));
  FrameOutputs g;
  g.tracks = {Out(0, 0.7, 7.0f)};
  g.boxes = {Out(8, 0.9, 3.0f), Out(200, 0.8)};  // IoU 0.43 with the track; one far away
  const auto tracks = m.Step(g);
  ASSERT_EQ(tracks.size(), 2u);
  EXPECT_EQ(tracks[0].id, 1);
  EXPECT_DOUBLE_EQ(tracks[0].box.left, 8.0);
  EXPECT_DOUBLE_EQ(tracks[0].score, 0.7);
  EXPECT_EQ(tracks[1].id, 2);
  EXPECT_DOUBLE_EQ(tracks[1].box.left, 200.0);
  EXPECT_EQ(m.Queries()[0].embedding, std::vector<float>{7.0f});
  EXPECT_DOUBLE_EQ(m.Queries()[0].box.left, 8.0);  // the next frame's reference box
}

TEST(TrackManager, AdoptionIsOneToOneByBestOverlap) {
  TrackManager m(Associating(0.3, 0.0));
  FrameOutputs f;
  f.boxes = {Out(0, 0.9), Out(60, 0.9)};
  m.Step(f);
  FrameOutputs g;
  g.tracks = {Out(0, 0.7), Out(60, 0.7)};
  // to track 1: IoU 0.33 (at 10) and 0.67 (at 4); to track 2: 0.6 (at 65)
  g.boxes = {Out(10, 0.95), Out(4, 0.5), Out(65, 0.6)};
  const auto tracks = m.Step(g);
  ASSERT_EQ(tracks.size(), 3u);
  EXPECT_DOUBLE_EQ(tracks[0].box.left, 4.0);
  EXPECT_DOUBLE_EQ(tracks[1].box.left, 65.0);
  EXPECT_EQ(tracks[2].id, 3);  // the unmatched box query at 10 (IoU 0.54 < 0.9 with track 1)
  EXPECT_DOUBLE_EQ(tracks[2].box.left, 10.0);
}

TEST(TrackManager, BoxQueriesBelowAdoptIouOrBelowTheBirthThresholdAreNotAdopted) {
  TrackManager m = WithOneTrackAt(0, Associating(0.3, 0.0));
  FrameOutputs g;
  g.tracks = {Out(0, 0.7)};
  g.boxes = {Out(12, 0.9), Out(2, 0.35)};  // IoU 0.25 < 0.3; score 0.35 < sigma_cls
  const auto tracks = m.Step(g);
  ASSERT_EQ(tracks.size(), 2u);
  EXPECT_DOUBLE_EQ(tracks[0].box.left, 0.0);
  EXPECT_EQ(tracks[1].id, 2);
  EXPECT_DOUBLE_EQ(tracks[1].box.left, 12.0);
}

// match_min_px: two far people 12 x 34 px, 24 px apart; the left one's track drifts 7 px toward
// the right one (IoU 5 / 19 = 0.26 with the box query that finds the left person again), so at
// adopt_iou 0.5 that box query starts a third track. match_min_px is in px of the network's input:
// 15 of them in a frame twice the input's width grow both boxes to 30 px (IoU 23 / 37 = 0.62),
// and the drifted track adopts the box query and keeps its id on the left person; in a frame of
// the input's width they grow to 15 px only (IoU 8 / 22 = 0.36)
TEST(TrackManager, MatchMinPxLetsADriftedTrackOnASmallPersonAdoptItsBoxQuery) {
  struct Case {
    double min_px, input_px;
    bool adopts;
  };
  for (const Case& k : {Case{0.0, 2.0, false}, Case{15.0, 2.0, true}, Case{15.0, 1.0, false}}) {
    TrackManagementConfig c = Associating(0.5, 0.0);
    c.match_min_px = k.min_px;
    TrackManager m(c);
    FrameOutputs f;
    f.boxes = {Far(284.0, 0.9, 1.0f), Far(308.0, 0.8, 2.0f)};
    ASSERT_EQ(m.Step(f).size(), 2u);
    FrameOutputs g;
    g.input_px = k.input_px;
    g.tracks = {Far(291.0, 0.7, 1.0f), Far(308.0, 0.7, 2.0f)};
    g.boxes = {Far(284.0, 0.9, 3.0f)};
    const auto tracks = m.Step(g);
    SCOPED_TRACE(testing::Message() << "match_min_px " << k.min_px << ", input_px " << k.input_px);
    if (k.adopts) {
      ASSERT_EQ(tracks.size(), 2u);
      EXPECT_EQ(tracks[0].id, 1);
      EXPECT_DOUBLE_EQ(tracks[0].box.left, 284.0);  // reported, and the next reference, there
      EXPECT_DOUBLE_EQ(m.Queries()[0].box.left, 284.0);
      EXPECT_EQ(tracks[1].id, 2);
      EXPECT_DOUBLE_EQ(tracks[1].box.left, 308.0);  // its neighbour's box query is not taken
    } else {
      ASSERT_EQ(tracks.size(), 3u);
      EXPECT_DOUBLE_EQ(tracks[0].box.left, 291.0);
      EXPECT_EQ(tracks[2].id, 3);
    }
  }
}

TEST(TrackManager, InactiveTrackIsReactivatedOnABoxQueryOverItsLastBox) {
  for (double reid_iou : {0.0, 0.5}) {
    TrackManager m = WithOneTrackAt(0, Associating(0.0, reid_iou));
    EXPECT_TRUE(m.Step(TracksAt(m, 0.1)).empty());  // inactive, last box at 0
    FrameOutputs g = TracksAt(m, 0.1);
    g.boxes = {Out(6, 0.8, 5.0f)};  // IoU 14 / 26 = 0.54 with the last box
    const auto tracks = m.Step(g);
    ASSERT_EQ(tracks.size(), 1u);
    if (reid_iou == 0.0) {
      EXPECT_EQ(tracks[0].id, 2);  // the paper's rule: a new id
      continue;
    }
    EXPECT_EQ(tracks[0].id, 1);
    EXPECT_DOUBLE_EQ(tracks[0].box.left, 6.0);
    EXPECT_DOUBLE_EQ(tracks[0].score, 0.8);
    ASSERT_EQ(m.Queries().size(), 1u);
    EXPECT_TRUE(m.Queries()[0].active);
    EXPECT_EQ(m.Queries()[0].inactive_frames, 0);
    EXPECT_EQ(m.Queries()[0].embedding, std::vector<float>{5.0f});
  }
}

TEST(TrackManager, ActiveTracksClaimBoxQueriesBeforeInactiveOnes) {
  TrackManager m(Associating(0.3, 0.3));
  FrameOutputs f;
  f.boxes = {Out(0, 0.9), Out(8, 0.9)};  // IoU 0.43 < sigma_iou: two tracks
  ASSERT_EQ(m.Step(f).size(), 2u);
  FrameOutputs lose;  // track 2 turns inactive, its last box at 8
  lose.tracks = {Out(0, 0.9), Out(30, 0.1)};
  m.Step(lose);
  FrameOutputs g;
  g.tracks = {Out(0, 0.9), Out(30, 0.1)};
  g.boxes = {Out(4, 0.9)};  // IoU 0.67 with both track 1's box and track 2's last box
  const auto tracks = m.Step(g);
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_EQ(tracks[0].id, 1);
  EXPECT_DOUBLE_EQ(tracks[0].box.left, 4.0);
  ASSERT_EQ(m.Queries().size(), 2u);
  EXPECT_FALSE(m.Queries()[1].active);
}

// Two tracks, 1 at left 0 and 2 at left 100; then track 2 turns inactive and its own query finds
// track 1's person (a crossing: the occluded person's track drifts onto the one in front).
// Returns the tracks reported when that query scores higher than track 1's.
std::vector<ManagedTrack> InactiveTrackQueryOnAnActiveTracksPerson(TrackManager& m) {
  FrameOutputs f;
  f.boxes = {Out(0, 0.9), Out(100, 0.9)};
  EXPECT_EQ(m.Step(f).size(), 2u);
  FrameOutputs lose;
  lose.tracks = {Out(0, 0.6), Out(100, 0.1)};
  EXPECT_EQ(m.Step(lose).size(), 1u);
  FrameOutputs g;
  g.tracks = {Out(1, 0.6), Out(0, 0.8)};  // IoU 19/21 >= sigma_iou 0.9
  return m.Step(g);
}

TEST(TrackManager, ByDefaultAReactivatedTrackCanTakeAnActiveTracksPlace) {
  EXPECT_EQ(TrackManagementConfig().active_first, 0);
  TrackManager m(Config());
  const auto tracks = InactiveTrackQueryOnAnActiveTracksPerson(m);
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_EQ(tracks[0].id, 2);  // the paper's NMS: by score
  EXPECT_FALSE(m.Queries()[0].active);
}

TEST(TrackManager, ActiveFirstKeepsTheActiveTrackAndLeavesTheOtherInactive) {
  TrackManagementConfig c = Config();
  c.active_first = 1;
  TrackManager m(c);
  const auto tracks = InactiveTrackQueryOnAnActiveTracksPerson(m);
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_EQ(tracks[0].id, 1);
  EXPECT_DOUBLE_EQ(tracks[0].box.left, 1.0);
  ASSERT_EQ(m.Queries().size(), 2u);
  EXPECT_FALSE(m.Queries()[1].active);
  EXPECT_EQ(m.Queries()[1].inactive_frames, 2);
  EXPECT_DOUBLE_EQ(m.Queries()[1].box.left, 100.0);  // keeps its last box
  // where no active track overlaps it, it is reactivated as usual
  FrameOutputs h;
  h.tracks = {Out(1, 0.6), Out(60, 0.8)};
  const auto again = m.Step(h);
  ASSERT_EQ(again.size(), 2u);
  EXPECT_EQ(again[1].id, 2);
  EXPECT_DOUBLE_EQ(again[1].box.left, 60.0);
}

// A standing person (track 1, left 100) and a passer-by (track 2, left 92) who walks in front:
// track 1's query jumps onto the passer-by (left 96, scoring higher) while track 2's follows them
// (left 95); the two new boxes overlap at IoU 19/21 >= sigma_iou 0.9. Returns the tracks reported.
std::vector<ManagedTrack> StandingTrackJumpsOntoAPasserBy(TrackManager& m) {
  FrameOutputs f;
  f.boxes = {Out(100, 0.9), Out(92, 0.9)};  // IoU 12/28: both born
  EXPECT_EQ(m.Step(f).size(), 2u);
  FrameOutputs g;
  g.tracks = {Out(96, 0.9), Out(95, 0.8)};
  return m.Step(g);
}

TEST(TrackManager, ByDefaultTheHigherScoringTrackTakesAPasserBy) {
  EXPECT_EQ(TrackManagementConfig().continuity_first, 0);
  TrackManager m(Config());
  const auto tracks = StandingTrackJumpsOntoAPasserBy(m);
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_EQ(tracks[0].id, 1);  // the paper's NMS: by score; the passer-by's id is lost
  EXPECT_DOUBLE_EQ(tracks[0].box.left, 96.0);
  EXPECT_FALSE(m.Queries()[1].active);
}

TEST(TrackManager, ContinuityFirstKeepsEachIdWhereItWas) {
  for (int active_first : {0, 1}) {
    SCOPED_TRACE(active_first);
    TrackManagementConfig c = Config();
    c.continuity_first = 1;
    c.active_first = active_first;
    TrackManager m(c);
    // IoU with the reference box: track 2 17/23 (moved 3 px), track 1 16/24 (jumped 4 px)
    const auto tracks = StandingTrackJumpsOntoAPasserBy(m);
    ASSERT_EQ(tracks.size(), 1u);
    EXPECT_EQ(tracks[0].id, 2);
    EXPECT_DOUBLE_EQ(tracks[0].box.left, 95.0);
    ASSERT_EQ(m.Queries().size(), 2u);
    EXPECT_FALSE(m.Queries()[0].active);
    EXPECT_DOUBLE_EQ(m.Queries()[0].box.left, 100.0);  // keeps its place for re-identification
    // when the standing person shows again, track 1's own query finds them and it is reactivated
    FrameOutputs h;
    h.tracks = {Out(100, 0.7), Out(85, 0.8)};
    const auto again = m.Step(h);
    ASSERT_EQ(again.size(), 2u);
    EXPECT_EQ(again[0].id, 1);
    EXPECT_DOUBLE_EQ(again[0].box.left, 100.0);
  }
}

// the rank is the overlap with the reference box, so with a motion prior a walking track is
// measured where its query was placed, ahead of its last box
TEST(TrackManager, ContinuityFirstMeasuresAgainstTheMotionPriorsReferenceBox) {
  for (double motion_prior : {0.0, 1.0}) {
    SCOPED_TRACE(motion_prior);
    TrackManagementConfig c = Config();
    c.continuity_first = 1;
    c.motion_prior = motion_prior;
    TrackManager m(c);
    FrameOutputs f;
    f.boxes = {Out(100, 0.9), Out(50, 0.9)};
    m.Step(f);
    FrameOutputs g;  // track 2 walks right 20 px: velocity EMA 10 px/frame
    g.tracks = {Out(100, 0.9), Out(70, 0.9)};
    ASSERT_EQ(m.Step(g).size(), 2u);
    ASSERT_DOUBLE_EQ(m.Queries()[1].vx, 10.0);
    // both find the walker: track 1 at 88 (IoU 8/32 with 100), track 2 at 89 (IoU 1/39 with its
    // last box at 70, 11/29 with its reference box at 80)
    FrameOutputs h;
    h.tracks = {Out(88, 0.9), Out(89, 0.8)};
    const auto tracks = m.Step(h);
    ASSERT_EQ(tracks.size(), 1u);
    EXPECT_EQ(tracks[0].id, motion_prior > 0 ? 2 : 1);
  }
}

// support_iou: a track that no support box above sigma_cls overlaps for support_frames frames
// becomes inactive, its own query cannot bring it back while unsupported, and it ages out
TEST(TrackManager, AnUnsupportedTrackEndsAfterSupportFrames) {
  const TrackManagementConfig c = SupportConfig();
  TrackManager m(c);
  BirthTwoTracks(&m);
  if (HasFatalFailure()) return;
  // track 1's query keeps scoring 0.8; only track 2 has a support box over it (and one at 0.3
  // near track 1, below sigma_cls, which does not count)
  auto frame = [&] {
    FrameOutputs g = TracksAt(m, 0.8);
    g.support = {Out(201, 0.9), Out(1, 0.3)};
    return m.Step(g);
  };
  EXPECT_EQ(frame().size(), 2u);  // track 1: 1 unsupported frame
  const auto third = frame();     // 2: inactive
  ASSERT_EQ(third.size(), 1u);
  EXPECT_EQ(third[0].id, 2);
  ASSERT_EQ(m.Queries().size(), 2u);
  EXPECT_FALSE(m.Queries()[0].active);
  EXPECT_EQ(frame().size(), 1u);  // its query scores again: still unsupported, still inactive
  frame();
  ASSERT_EQ(m.Queries().size(), 1u);  // inactive past n_reid: removed
  EXPECT_EQ(m.Queries()[0].id, 2);
}

// support_hold: the unsupported track stays, unreported, while its own query scores (past n_reid),
// comes back with its id once a support box overlaps it, and ages out once its query misses
TEST(TrackManager, SupportHoldKeepsAnEndedTrackUntilItIsSupportedAgain) {
  TrackManagementConfig c = SupportConfig();
  c.support_hold = 1;
  TrackManager m(c);
  BirthTwoTracks(&m);
  if (HasFatalFailure()) return;
  // track 2's query scores 0.8 and has a support box; track 1's query scores score_1
  auto frame = [&](bool support_track_1, double score_1) {
    FrameOutputs g = TracksAtExcept(m, 0.8, /*id=*/1, score_1);
    g.support = {Out(201, 0.9)};
    if (support_track_1) g.support.push_back(Out(1, 0.9));
    return m.Step(g);
  };
  EXPECT_EQ(frame(false, 0.8).size(), 2u);  // track 1: 1 unsupported frame
  for (int k = 0; k < 5; ++k) {             // from the 2nd on: hidden, for more than n_reid frames
    const auto tracks = frame(false, 0.8);
    ASSERT_EQ(tracks.size(), 1u) << "frame " << k;
    EXPECT_EQ(tracks[0].id, 2);
    ASSERT_EQ(m.Queries().size(), 2u) << "frame " << k;
  }
  const auto back = frame(true, 0.8);  // supported again: reported with its id
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].id, 1);
  frame(false, 0.8);
  frame(false, 0.8);                              // hidden again
  for (int k = 0; k < 3; ++k) frame(false, 0.1);  // its query misses: ages past n_reid
  ASSERT_EQ(m.Queries().size(), 1u);
  EXPECT_EQ(m.Queries()[0].id, 2);
}

// birth_ioa: a box query lying mostly inside an active track's box (a part of a near person)
// starts no track, though its IoU with that box is far below sigma_iou; off, it does
TEST(TrackManager, BirthIoaStopsABoxInsideAnActiveTrackFromStartingATrack) {
  for (const double ioa : {0.8, 0.0}) {
    TrackManagementConfig c = Config();
    c.birth_ioa = ioa;
    TrackManager m(c);
    FrameOutputs f;
    f.boxes = {QueryOutput{Box{0.0, 0.0, 100.0, 200.0}, 0.9, {0.0f}}};  // a near person
    ASSERT_EQ(m.Step(f).size(), 1u);
    FrameOutputs g = TracksAt(m, 0.9);
    g.boxes = {QueryOutput{Box{60.0, 100.0, 20.0, 50.0}, 0.9, {1.0f}},   // inside it: IoU 0.05
               QueryOutput{Box{90.0, 100.0, 20.0, 50.0}, 0.9, {2.0f}}};  // half outside it
    const auto tracks = m.Step(g);
    EXPECT_EQ(tracks.size(), ioa > 0.0 ? 2u : 3u) << "birth_ioa " << ioa;
  }
}

// nms_min_px: two tracks on one far person 12 px wide, 6 px apart (IoU 0.33), both survive the
// NMS at sigma_iou 0.4; with the boxes grown to 24 px before it (IoU 0.6) the weaker one goes
// inactive, and a new box 6 px from the kept one starts no track
TEST(TrackManager, NmsMinPxSuppressesDuplicatesOnASmallPerson) {
  for (const double min_px : {0.0, 24.0}) {
    TrackManagementConfig c = Config();
    c.sigma_iou = 0.4;
    c.nms_min_px = min_px;
    TrackManager m(c);
    FrameOutputs f;
    f.boxes = {Far(100.0, 0.9, 0.0f), Far(200.0, 0.8, 1.0f)};
    ASSERT_EQ(m.Step(f).size(), 2u);
    FrameOutputs g;  // both tracks move onto one person, 6 px apart
    g.tracks = {Far(100.0, 0.9, 0.0f), Far(106.0, 0.8, 1.0f)};
    g.boxes = {Far(94.0, 0.9, 2.0f)};
    const auto tracks = m.Step(g);
    EXPECT_EQ(tracks.size(), min_px > 0.0 ? 1u : 3u) << "nms_min_px " << min_px;
  }
}

// A manager with birth_support on (Config() with support boxes at IoU >= 0.5 and the given
// birth_ioa, support_frames and birth_support_frames) after one frame that started a track on
// `near`, supported
TrackManager TrackingNear(const QueryOutput& near, double birth_ioa, int support_frames,
                          int birth_support_frames = 1) {
  TrackManagementConfig c = Config();
  c.birth_ioa = birth_ioa;
  c.birth_support = 1;
  c.birth_support_frames = birth_support_frames;
  c.support_iou = 0.5;
  c.support_frames = support_frames;
  TrackManager m(c);
  FrameOutputs f;
  f.boxes = {near};
  f.support = {near};
  EXPECT_EQ(m.Step(f).size(), 1u);
  return m;
}

// birth_support: a box inside an active track's box starts a track after all when a support box
// (score > sigma_cls, IoU >= support_iou) is over it; with birth_ioa 0 every birth needs one
TEST(TrackManager, BirthSupportLetsOnlySupportedBoxesStartTracks) {
  const QueryOutput near{Box{0.0, 0.0, 100.0, 200.0}, 0.9, {0.0f}};
  const QueryOutput part{Box{60.0, 100.0, 20.0, 50.0}, 0.9, {1.0f}};    // inside near: IoU 0.05
  const QueryOutput apart{Box{300.0, 100.0, 20.0, 50.0}, 0.9, {2.0f}};  // outside every track
  const QueryOutput weak{Box{61.0, 100.0, 20.0, 50.0}, 0.3, {3.0f}};    // over part, below sigma
  const QueryOutput strong{Box{61.0, 100.0, 20.0, 50.0}, 0.8, {4.0f}};  // over part
  struct Case {
    double birth_ioa;
    std::vector<QueryOutput> support;
    size_t tracks;
  };
  for (const Case& k : {Case{0.8, {}, 2u}, Case{0.8, {weak}, 2u}, Case{0.8, {strong}, 3u},
                        Case{0.0, {strong}, 2u}, Case{0.0, {}, 1u}}) {
    TrackManager m = TrackingNear(near, k.birth_ioa, /*support_frames=*/5);
    ASSERT_EQ(m.Queries().size(), 1u);
    FrameOutputs g = TracksAt(m, 0.9);
    g.boxes = {part, apart};
    g.support = k.support;
    g.support.push_back(near);
    EXPECT_EQ(m.Step(g).size(), k.tracks)
        << "birth_ioa " << k.birth_ioa << ", " << k.support.size() << " support boxes";
  }
}

// support_score: a track whose own query scores above it supports itself; one that scores at or
// below it still needs a support box
TEST(TrackManager, SupportScoreLetsAConfidentTrackSupportItself) {
  TrackManagementConfig c = SupportConfig();
  c.support_score = 0.7;
  TrackManager m(c);
  BirthTwoTracks(&m);
  if (HasFatalFailure()) return;
  // no support boxes at all; track 1's query scores 0.8 (above 0.7), track 2's 0.6 (at or below)
  auto frame = [&] { return m.Step(TracksAtExcept(m, 0.8, /*id=*/2, 0.6)); };
  EXPECT_EQ(frame().size(), 2u);  // track 2: 1 unsupported frame
  for (int k = 0; k < 4; ++k) {   // track 2 ends; track 1 lives on its own score
    const auto tracks = frame();
    ASSERT_EQ(tracks.size(), 1u) << "frame " << k;
    EXPECT_EQ(tracks[0].id, 1);
  }
}

// support_every: support is checked in every other frame only, a failed check counting 2 frames;
// in the skipped frames no track is checked (track 2's support box comes only with the checks)
// and a held track stays hidden though its query scores
TEST(TrackManager, SupportEveryChecksEveryNthFrameAndCountsTheFramesBetween) {
  TrackManagementConfig c = SupportConfig();
  c.support_frames = 4;
  c.support_every = 2;
  c.support_hold = 1;
  TrackManager m(c);
  BirthTwoTracks(&m);
  if (HasFatalFailure()) return;
  // both queries score 0.8; in a checked frame track 2 has a support box, track 1 only when asked
  auto frame = [&](bool checked, bool support_track_1 = false) {
    FrameOutputs g = TracksAt(m, 0.8);
    g.support_skipped = !checked;
    if (checked) g.support = {Out(201, 0.9)};
    if (support_track_1) g.support.push_back(Out(1, 0.9));
    return m.Step(g);
  };
  EXPECT_EQ(frame(false).size(), 2u);  // skipped: no one checked
  EXPECT_EQ(frame(true).size(), 2u);   // track 1 fails: 2 unsupported frames
  EXPECT_EQ(frame(false).size(), 2u);  // skipped: still 2
  const auto ended = frame(true);      // fails again: 4, so held
  ASSERT_EQ(ended.size(), 1u);
  EXPECT_EQ(ended[0].id, 2);
  const auto between = frame(false);  // skipped: held, though its query scores
  ASSERT_EQ(between.size(), 1u);
  EXPECT_EQ(between[0].id, 2);
  EXPECT_EQ(frame(true, /*support_track_1=*/true).size(), 2u);  // supported: back
}

// a supported frame restarts the count; off (support_iou 0) a track lives on its query alone
TEST(TrackManager, SupportRestartsTheCountAndIsOffByDefault) {
  TrackManagementConfig c = Config();
  c.support_iou = 0.5;
  c.support_frames = 2;
  for (const bool on : {true, false}) {
    TrackManager m(on ? c : Config());
    FrameOutputs f;
    f.boxes = {Out(0, 0.9)};
    m.Step(f);
    for (int k = 0; k < 6; ++k) {
      FrameOutputs g = TracksAt(m, 0.8);
      if (k % 2 == 1) g.support = {Out(1, 0.5)};  // supported every other frame
      ASSERT_EQ(m.Step(g).size(), 1u) << "frame " << k;
    }
    m.Step(TracksAt(m, 0.8));  // two unsupported frames in a row
    EXPECT_EQ(m.Step(TracksAt(m, 0.8)).size(), on ? 0u : 1u);
  }
}

TEST(TrackManagementOverrides, ApplyToReplacesOnlyTheSetFields) {
  TrackManagementOverrides o;
  EXPECT_FALSE(o.Any());
  o.sigma_birth = 0.6;
  o.birth_frames = 3;
  EXPECT_TRUE(o.Any());
  TrackManagementConfig base;
  base.sigma_cls = 0.45;
  const TrackManagementConfig c = o.ApplyTo(base);
  EXPECT_DOUBLE_EQ(c.sigma_birth, 0.6);
  EXPECT_EQ(c.birth_frames, 3);
  EXPECT_DOUBLE_EQ(c.sigma_cls, 0.45);
  EXPECT_DOUBLE_EQ(c.sigma_iou, base.sigma_iou);
  EXPECT_EQ(c.n_reid, base.n_reid);
}

TEST(TrackManagementOverrides, MergeLetsTheLaterWinAndKeepsTheRest) {
  TrackManagementOverrides first, later;
  first.sigma_cls = 0.3;
  first.n_reid = 9;
  later.sigma_cls = 0.5;
  later.sigma_iou = 0.7;
  first.Merge(later);
  EXPECT_EQ(first.sigma_cls, std::optional<double>(0.5));
  EXPECT_EQ(first.sigma_iou, std::optional<double>(0.7));
  EXPECT_EQ(first.n_reid, std::optional<int>(9));
  EXPECT_FALSE(first.birth_frames.has_value());
  EXPECT_FALSE(first.sigma_birth.has_value());
}

// birth_support_frames 3: a part box that support lets through is tentative (unreported) until a
// support box has overlapped it in 3 frames, its birth frame included, then reported with its id;
// one supported only at birth is dropped when support ends it (support_frames 2); a box outside
// every track is reported at once
TEST(TrackManager, BirthSupportFramesKeepsASupportedPartTentativeUntilSupportedAgain) {
  const QueryOutput near{Box{0.0, 0.0, 100.0, 200.0}, 0.9, {0.0f}};
  const QueryOutput part{Box{60.0, 100.0, 20.0, 50.0}, 0.9, {1.0f}};    // inside near: IoU 0.05
  const QueryOutput apart{Box{300.0, 100.0, 20.0, 50.0}, 0.9, {2.0f}};  // outside every track
  for (const bool supported_later : {true, false}) {
    TrackManager m = TrackingNear(near, /*birth_ioa=*/0.8, /*support_frames=*/2,
                                  /*birth_support_frames=*/3);
    ASSERT_EQ(m.Queries().size(), 1u);
    FrameOutputs g = TracksAt(m, 0.9);
    g.boxes = {part, apart};
    g.support = {near, part, apart};
    ASSERT_EQ(m.Step(g).size(), 2u) << "the part is tentative, the apart box is reported";
    ASSERT_EQ(m.Queries().size(), 3u);
    std::vector<size_t> reported;
    for (int frame = 0; frame < 3; ++frame) {
      FrameOutputs h = TracksAt(m, 0.9);
      h.support = {near, apart};
      if (supported_later) h.support.push_back(part);
      reported.push_back(m.Step(h).size());
    }
    if (supported_later) {
      EXPECT_EQ(reported, (std::vector<size_t>{2u, 3u, 3u})) << "confirmed at its third support";
    } else {
      EXPECT_EQ(reported, (std::vector<size_t>{2u, 2u, 2u}));
      EXPECT_EQ(m.Queries().size(), 2u) << "dropped once support ended it";
    }
  }
}

}  // namespace
}  // namespace ldt::tracker::ldtrack
