// Keyframe tracks against closed forms: step, linear and cubic Hermite interpolation (the
// spline through its keys with the given tangents), Catmull-Rom tangents, rotations by
// slerp; the track and clip checks; clip time for every loop mode; applying a clip.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "rastrum/anim/keyframes.hpp"
#include "rastrum/render3d/transform3d.hpp"

namespace rastrum::anim {
namespace {

Key key(double t, double x, double y = 0, double z = 0) {
  Key k;
  k.time = t;
  k.value = {x, y, z, 0};
  return k;
}

Key rotation_key(double t, const Quat& q) {
  Key k;
  k.time = t;
  k.value = {q.x, q.y, q.z, q.w};
  return k;
}

// A random track: 2 to 8 keys at increasing random times, random values and tangents.
Track random_track(std::mt19937& rng, Interpolation interpolation) {
  std::uniform_real_distribution<double> dt(0.1, 2), v(-5, 5);
  Track track;
  track.node = 0;
  track.interpolation = interpolation;
  const int n = std::uniform_int_distribution<int>(2, 8)(rng);
  double t = std::uniform_real_distribution<double>(0, 1)(rng);
  for (int k = 0; k < n; ++k) {
    Key key;
    key.time = t;
    for (int c = 0; c < 3; ++c) {
      key.value[c] = v(rng);
      key.in_tangent[c] = v(rng);
      key.out_tangent[c] = v(rng);
    }
    track.keys.push_back(key);
    t += dt(rng);
  }
  return track;
}

double component(Vec3d v, int c) {
  return c == 0 ? v.x : c == 1 ? v.y : v.z;
}

TEST(Track, StepHoldsTheLastKeyAtOrBefore) {
  std::mt19937 rng(1);
  for (int i = 0; i < 500; ++i) {
    const Track track = random_track(rng, Interpolation::step);
    ASSERT_TRUE(check_track(track).ok());
    const auto& keys = track.keys;
    for (std::size_t k = 0; k + 1 < keys.size(); ++k) {
      for (double u : {0.0, 0.3, 0.999}) {
        const double t = keys[k].time + u * (keys[k + 1].time - keys[k].time);
        const Vec3d s = sample_vector(track, t);
        for (int c = 0; c < 3; ++c)
          ASSERT_EQ(component(s, c), keys[k].value[c]);
      }
    }
    // Before the first key the first value, from the last key on the last value.
    EXPECT_EQ(sample_vector(track, keys.front().time - 1).x, keys.front().value[0]);
    EXPECT_EQ(sample_vector(track, keys.back().time).x, keys.back().value[0]);
    EXPECT_EQ(sample_vector(track, keys.back().time + 5).y, keys.back().value[1]);
  }
}

TEST(Track, LinearIsTheChord) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int i = 0; i < 500; ++i) {
    const Track track = random_track(rng, Interpolation::linear);
    const auto& keys = track.keys;
    for (std::size_t k = 0; k + 1 < keys.size(); ++k) {
      const double u = unit(rng);
      const double t = keys[k].time + u * (keys[k + 1].time - keys[k].time);
      const Vec3d s = sample_vector(track, t);
      for (int c = 0; c < 3; ++c)
        ASSERT_NEAR(component(s, c), (1 - u) * keys[k].value[c] + u * keys[k + 1].value[c], 1e-12);
    }
  }
}

// Cubic Hermite: passes through the keys, and its one-sided derivatives at a key are the
// key's tangents (out on the right, in on the left), checked with the analytic derivative
// of the Hermite basis and with a finite difference just inside the segment.
TEST(Track, CubicPassesThroughKeysWithTheirTangents) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int i = 0; i < 1000; ++i) {
    const Track track = random_track(rng, Interpolation::cubic);
    ASSERT_TRUE(check_track(track).ok());
    const auto& keys = track.keys;
    for (std::size_t k = 0; k + 1 < keys.size(); ++k) {
      const Key& a = keys[k];
      const Key& b = keys[k + 1];
      const double d = b.time - a.time;
      // Through the keys.
      const Vec3d at_a = sample_vector(track, a.time);
      for (int c = 0; c < 3; ++c)
        ASSERT_NEAR(component(at_a, c), a.value[c], 1e-12);
      // The closed form at a random u, and its derivative in t:
      // p'(t) = [(6u^2 - 6u)(v_a - v_b) + (3u^2 - 4u + 1) d out_a + (3u^2 - 2u) d in_b] / d.
      const double u = unit(rng);
      const Vec3d s = sample_vector(track, a.time + u * d);
      for (int c = 0; c < 3; ++c) {
        const double expected = (2 * u * u * u - 3 * u * u + 1) * a.value[c] +
                                (u * u * u - 2 * u * u + u) * d * a.out_tangent[c] +
                                (-2 * u * u * u + 3 * u * u) * b.value[c] +
                                (u * u * u - u * u) * d * b.in_tangent[c];
        ASSERT_NEAR(component(s, c), expected, 1e-10);
      }
      auto derivative = [&](double uu, int c) {
        return ((6 * uu * uu - 6 * uu) * (a.value[c] - b.value[c]) +
                (3 * uu * uu - 4 * uu + 1) * d * a.out_tangent[c] +
                (3 * uu * uu - 2 * uu) * d * b.in_tangent[c]) /
               d;
      };
      for (int c = 0; c < 3; ++c) {
        ASSERT_NEAR(derivative(0, c), a.out_tangent[c], 1e-12);
        ASSERT_NEAR(derivative(1, c), b.in_tangent[c], 1e-12);
      }
      // Symmetric differences centred just inside the segment, at h and d - h.
      const double h = 1e-4 * d, e = 1e-6 * d;
      const Vec3d l0 = sample_vector(track, a.time + h - e),
                  l1 = sample_vector(track, a.time + h + e);
      const Vec3d r0 = sample_vector(track, b.time - h - e),
                  r1 = sample_vector(track, b.time - h + e);
      for (int c = 0; c < 3; ++c) {
        // The derivative moves by at most |p''| h from the key's tangent, and
        // |p''| <= (6 |va - vb| + 4 d |out| + 4 d |in|) / d^2 <= (60 + 40 d) / d^2 here.
        const double slack = 1e-6 + (60 + 40 * d) * h / (d * d);
        ASSERT_NEAR((component(l1, c) - component(l0, c)) / (2 * e), a.out_tangent[c], slack);
        ASSERT_NEAR((component(r1, c) - component(r0, c)) / (2 * e), b.in_tangent[c], slack);
      }
    }
    const Vec3d at_end = sample_vector(track, keys.back().time);
    EXPECT_NEAR(at_end.z, keys.back().value[2], 1e-12);
  }
}

TEST(Track, CatmullRomTangents) {
  Track track;
  track.interpolation = Interpolation::cubic;
  track.keys = {key(0, 0), key(1, 1, 2), key(3, 5, -2), key(4, 4)};
  set_catmull_rom_tangents(track);
  // Inside: (v[k+1] - v[k-1]) / (t[k+1] - t[k-1]); at the ends one-sided.
  EXPECT_DOUBLE_EQ(track.keys[0].out_tangent[0], 1.0);
  EXPECT_DOUBLE_EQ(track.keys[1].out_tangent[0], 5.0 / 3);
  EXPECT_DOUBLE_EQ(track.keys[1].in_tangent[0], 5.0 / 3);
  EXPECT_DOUBLE_EQ(track.keys[1].out_tangent[1], -2.0 / 3);
  EXPECT_DOUBLE_EQ(track.keys[2].in_tangent[0], 1.0);
  EXPECT_DOUBLE_EQ(track.keys[2].out_tangent[1], -2.0 / 3);
  EXPECT_DOUBLE_EQ(track.keys[3].in_tangent[0], -1.0);
  EXPECT_DOUBLE_EQ(track.keys[3].in_tangent[1], 2.0);
  // The spline with these tangents has them as derivatives at the keys.
  const double e = 1e-6;
  const double slope = (sample_vector(track, 1 + e).x - sample_vector(track, 1 - e).x) / (2 * e);
  EXPECT_NEAR(slope, 5.0 / 3, 1e-5);
  // Linear tracks are left alone.
  Track linear = track;
  linear.interpolation = Interpolation::linear;
  linear.keys[1].out_tangent = {9, 9, 9, 9};
  const Track before = linear;
  set_catmull_rom_tangents(linear);
  EXPECT_EQ(linear, before);
}

TEST(Track, LinearRotationIsSlerp) {
  std::mt19937 rng(4);
  std::normal_distribution<double> g(0, 1);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int i = 0; i < 2000; ++i) {
    const Quat a = normalized({g(rng), g(rng), g(rng), g(rng)});
    const Quat b = normalized({g(rng), g(rng), g(rng), g(rng)});
    Track track;
    track.path = TrackPath::rotation;
    track.interpolation = Interpolation::linear;
    // The second key not normalised: sampling normalises it.
    track.keys = {rotation_key(1, a), rotation_key(3, {2 * b.w, 2 * b.x, 2 * b.y, 2 * b.z})};
    ASSERT_TRUE(check_track(track).ok());
    const double u = unit(rng);
    const Quat s = sample_rotation(track, 1 + 2 * u);
    const Quat e = slerp(a, b, u);
    ASSERT_NEAR(s.w, e.w, 1e-14);
    ASSERT_NEAR(s.x, e.x, 1e-14);
    ASSERT_NEAR(s.y, e.y, 1e-14);
    ASSERT_NEAR(s.z, e.z, 1e-14);
  }
}

TEST(Track, CubicRotationIsNormalised) {
  Track track;
  track.path = TrackPath::rotation;
  track.interpolation = Interpolation::cubic;
  track.keys = {rotation_key(0, {1, 0, 0, 0}), rotation_key(1, from_axis_angle(90, {0, 0, 1}))};
  set_catmull_rom_tangents(track);
  for (double t = 0; t <= 1; t += 0.125) {
    const Quat q = sample_rotation(track, t);
    EXPECT_NEAR(norm(q), 1, 1e-14);
  }
}

TEST(Track, CheckErrorsNameTheKey) {
  Track track;
  EXPECT_FALSE(check_track(track).ok());  // empty
  track.keys = {key(0, 1), key(1, 2), key(1, 3)};
  Status s = check_track(track);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("keys[2]"), std::string::npos) << s.message();
  track.keys[2].time = 0.5;  // decreasing
  EXPECT_FALSE(check_track(track).ok());
  track.keys[2].time = 2;
  EXPECT_TRUE(check_track(track).ok());
  track.keys[1].value[1] = std::numeric_limits<double>::quiet_NaN();
  s = check_track(track);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("keys[1]"), std::string::npos) << s.message();
  track.keys[1].value[1] = 0;
  track.keys[0].out_tangent[2] = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(check_track(track).ok());
  track.keys[0].out_tangent[2] = 0;
  track.keys[0].time = -1;
  EXPECT_FALSE(check_track(track).ok());
  track.keys[0].time = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(check_track(track).ok());
  track.keys[0].time = 0;
  EXPECT_TRUE(check_track(track).ok());
  // A zero quaternion is no rotation; as a translation it is fine.
  track.keys[1].value = {0, 0, 0, 0};
  EXPECT_TRUE(check_track(track).ok());
  track.path = TrackPath::rotation;
  s = check_track(track);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("keys[1]"), std::string::npos) << s.message();
}

Clip clip_with(Loop loop, double duration, double start, double speed) {
  Clip clip;
  clip.loop = loop;
  clip.duration = duration;
  clip.start = start;
  clip.speed = speed;
  Track track;
  track.keys = {key(0, 0), key(duration > 0 ? duration : 2, 1)};
  clip.tracks.push_back(track);
  return clip;
}

TEST(Clip, Checks) {
  EXPECT_TRUE(check_clip(clip_with(Loop::once, 2, 0, 1)).ok());
  EXPECT_TRUE(check_clip(clip_with(Loop::once, 0, 0, 1)).ok());
  EXPECT_FALSE(check_clip(clip_with(Loop::repeat, 0, 0, 1)).ok());
  EXPECT_FALSE(check_clip(clip_with(Loop::ping_pong, 0, 0, 1)).ok());
  EXPECT_FALSE(check_clip(clip_with(Loop::once, -1, 0, 1)).ok());
  EXPECT_FALSE(check_clip(clip_with(Loop::once, 2, 0, 0)).ok());
  EXPECT_FALSE(check_clip(clip_with(Loop::once, 2, 0, -1)).ok());
  EXPECT_FALSE(check_clip(clip_with(Loop::once, 2, std::nan(""), 1)).ok());
  EXPECT_FALSE(
      check_clip(clip_with(Loop::once, std::numeric_limits<double>::infinity(), 0, 1)).ok());
  Clip bad = clip_with(Loop::once, 2, 0, 1);
  bad.tracks.push_back(Track{});
  const Status s = check_clip(bad);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("tracks[1]"), std::string::npos) << s.message();
}

TEST(Clip, TimeForEveryLoopMode) {
  // Once: (t - start) * speed, clamped to [0, duration].
  const Clip once = clip_with(Loop::once, 4, 1, 2);
  EXPECT_DOUBLE_EQ(clip_time(once, 0), 0);
  EXPECT_DOUBLE_EQ(clip_time(once, 1), 0);
  EXPECT_DOUBLE_EQ(clip_time(once, 2), 2);
  EXPECT_DOUBLE_EQ(clip_time(once, 3), 4);
  EXPECT_DOUBLE_EQ(clip_time(once, 10), 4);
  // A clip without a duration plays to its last key.
  EXPECT_DOUBLE_EQ(end_time(clip_with(Loop::once, 0, 0, 1)), 2);
  EXPECT_DOUBLE_EQ(clip_time(clip_with(Loop::once, 0, 0, 1), 1.5), 1.5);
  EXPECT_DOUBLE_EQ(clip_time(clip_with(Loop::once, 0, 0, 1), 7), 2);

  // Repeat: wraps around the duration.
  const Clip repeat = clip_with(Loop::repeat, 3, 2, 0.5);
  EXPECT_DOUBLE_EQ(clip_time(repeat, 1), 0);
  EXPECT_DOUBLE_EQ(clip_time(repeat, 4), 1);
  EXPECT_DOUBLE_EQ(clip_time(repeat, 8), 0);
  EXPECT_DOUBLE_EQ(clip_time(repeat, 9), 0.5);
  EXPECT_NEAR(clip_time(repeat, 2 + 2 * 31.25), 1.25, 1e-12);

  // Ping-pong: forwards, then backwards.
  const Clip pp = clip_with(Loop::ping_pong, 2, 1, 1);
  EXPECT_DOUBLE_EQ(clip_time(pp, 0.5), 0);
  EXPECT_DOUBLE_EQ(clip_time(pp, 2), 1);
  EXPECT_DOUBLE_EQ(clip_time(pp, 3), 2);
  EXPECT_DOUBLE_EQ(clip_time(pp, 3.5), 1.5);
  EXPECT_DOUBLE_EQ(clip_time(pp, 4.75), 0.25);
  EXPECT_DOUBLE_EQ(clip_time(pp, 5), 0);
  EXPECT_DOUBLE_EQ(clip_time(pp, 5.5), 0.5);
  const Clip fast = clip_with(Loop::ping_pong, 2, 0, 3);
  EXPECT_DOUBLE_EQ(clip_time(fast, 1), 1);  // local 3: 1 back from the end
}

TEST(Clip, ApplyOverwritesTheTrackedComponents) {
  Clip clip;
  clip.duration = 2;
  Track tr;
  tr.node = 1;
  tr.path = TrackPath::translation;
  tr.keys = {key(0, 0, 0, 0), key(2, 4, 2, 0)};
  Track rot;
  rot.node = 0;
  rot.path = TrackPath::rotation;
  rot.keys = {rotation_key(0, {1, 0, 0, 0}), rotation_key(2, from_axis_angle(90, {0, 1, 0}))};
  Track sc;
  sc.node = 1;
  sc.path = TrackPath::scale;
  sc.interpolation = Interpolation::step;
  sc.keys = {key(0, 1, 1, 1), key(1, 2, 3, 4)};
  Track outside;
  outside.node = 7;
  outside.keys = {key(0, 1)};
  clip.tracks = {tr, rot, sc, outside};
  ASSERT_TRUE(check_clip(clip).ok());

  std::vector<Trs> pose(2);
  pose[0].translation = {5, 6, 7};
  apply_clip(clip, 1, pose);
  EXPECT_EQ(pose[0].translation, (Vec3d{5, 6, 7}));  // untracked: kept
  const Quat half = from_axis_angle(45, {0, 1, 0});
  EXPECT_NEAR(pose[0].rotation.w, half.w, 1e-14);
  EXPECT_NEAR(pose[0].rotation.y, half.y, 1e-14);
  EXPECT_NEAR(pose[1].translation.x, 2, 1e-14);
  EXPECT_NEAR(pose[1].translation.y, 1, 1e-14);
  EXPECT_EQ(pose[1].scale, (Vec3d{2, 3, 4}));
  // The pose as matrices: T R S.
  const Mat4 m = to_matrix(pose[1]);
  EXPECT_EQ(m, render3d::translation({2, 1, 0}) * render3d::scaling(2, 3, 4));
}

}  // namespace
}  // namespace rastrum::anim
