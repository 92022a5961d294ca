// Keyframed transforms: tracks of keys for a node's translation, rotation and scale,
// sampled with step, linear or cubic (Hermite) spline interpolation, and clips that
// group tracks with a duration and a way of looping. The model is glTF 2.0's
// animation model, so imported glTF animations and scene-file animations are one thing.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "rastrum/anim/quaternion.hpp"
#include "rastrum/core/result.hpp"
#include "rastrum/core/vec.hpp"

namespace rastrum::anim {

// A node's local transform as T * R * S (scale first, then rotate, then translate).
struct Trs {
  Vec3d translation{0, 0, 0};
  Quat rotation{1, 0, 0, 0};
  Vec3d scale{1, 1, 1};
  friend bool operator==(const Trs&, const Trs&) = default;
};
Mat4 to_matrix(const Trs& trs);

enum class Interpolation {
  step,    // the value of the last key at or before t
  linear,  // lerp; slerp for rotations
  cubic,   // cubic Hermite spline through the keys with their in and out tangents
};

enum class TrackPath { translation, rotation, scale };

// One key. Tangents are used by cubic tracks only; they are derivatives with respect to
// time (per second), as glTF's in- and out-tangents are. For rotations the value and
// tangents are quaternions as (x, y, z, w) in `value`/`in_tangent`/`out_tangent`; for
// translation and scale only the first three components are used.
struct Key {
  double time = 0;
  std::array<double, 4> value{0, 0, 0, 0};
  std::array<double, 4> in_tangent{0, 0, 0, 0};
  std::array<double, 4> out_tangent{0, 0, 0, 0};
  friend bool operator==(const Key&, const Key&) = default;
};

// The keys of one property of one node: at least one key, times finite, >= 0 and strictly
// increasing, values and tangents finite, rotation values nonzero.
struct Track {
  int node = -1;  // an index into the caller's node list
  TrackPath path = TrackPath::translation;
  Interpolation interpolation = Interpolation::linear;
  std::vector<Key> keys;
  friend bool operator==(const Track&, const Track&) = default;
};

// Checks the invariants above; the error names the key that breaks one.
Status check_track(const Track& track);

// Fills missing cubic tangents (a track made without any) with Catmull-Rom tangents:
// (v[k+1] - v[k-1]) / (t[k+1] - t[k-1]), one-sided at the ends. Leaves other tracks alone.
void set_catmull_rom_tangents(Track& track);

// The track's value at time t (seconds): before the first key the first value, after the
// last key the last value. Rotations come out normalised. Cubic interpolation between
// keys k and k+1, with d = t[k+1] - t[k] and u = (t - t[k]) / d, is
//   (2u^3 - 3u^2 + 1) v_k + (u^3 - 2u^2 + u) d out_k + (-2u^3 + 3u^2) v_k+1 + (u^3 - u^2) d in_k+1,
// the glTF 2.0 formula; rotations are normalised after it.
Vec3d sample_vector(const Track& track, double t);
Quat sample_rotation(const Track& track, double t);

enum class Loop {
  once,       // after the end the clip holds its last pose
  repeat,     // time wraps around the duration
  ping_pong,  // forwards, then backwards, and so on
};

// Tracks played together. A clip's local time is (t - start) * speed, then mapped into
// [0, duration] by its loop mode; before its start a clip shows its first pose.
struct Clip {
  std::string name;
  double start = 0;     // when the clip begins, in scene seconds
  double duration = 0;  // > 0 for a repeating clip; by default the last key's time
  double speed = 1;     // > 0
  Loop loop = Loop::once;
  std::vector<Track> tracks;
  friend bool operator==(const Clip&, const Clip&) = default;
};

// The last key time over every track.
double end_time(const Clip& clip);
// Checks every track, and that duration, start and speed are finite, duration >= 0 and
// speed > 0 (a repeating or ping-pong clip needs duration > 0).
Status check_clip(const Clip& clip);
// Scene time -> the clip's local time, by start, speed and loop.
double clip_time(const Clip& clip, double scene_time);

// Applies a clip at scene time t to a pose: every track overwrites its component of
// pose[track.node]. Tracks whose node is outside the pose are ignored (check them first).
void apply_clip(const Clip& clip, double scene_time, std::vector<Trs>& pose);

}  // namespace rastrum::anim
