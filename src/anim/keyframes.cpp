// Sampling keyframe tracks and clips.
#include "rastrum/anim/keyframes.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace rastrum::anim {
namespace {

bool finite4(const std::array<double, 4>& v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]) && std::isfinite(v[3]);
}

Quat as_quat(const std::array<double, 4>& v) {
  return {v[3], v[0], v[1], v[2]};
}
Vec3d as_vec(const std::array<double, 4>& v) {
  return {v[0], v[1], v[2]};
}

// The segment [k, k+1] holding t, with u in [0, 1]; the caller handles t outside the keys.
std::size_t segment(const std::vector<Key>& keys, double t) {
  // The first key whose time is greater than t, minus one.
  auto it = std::upper_bound(keys.begin(), keys.end(), t,
                             [](double time, const Key& key) { return time < key.time; });
  return std::size_t(it - keys.begin()) - 1;
}

std::array<double, 4> hermite(const Key& a, const Key& b, double u, int components) {
  const double d = b.time - a.time;
  const double u2 = u * u, u3 = u2 * u;
  const double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u;
  const double h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
  std::array<double, 4> r{0, 0, 0, 0};
  for (int c = 0; c < components; ++c)
    r[c] = h00 * a.value[c] + h10 * d * a.out_tangent[c] + h01 * b.value[c] +
           h11 * d * b.in_tangent[c];
  return r;
}

// The value at t as raw components (rotations not yet normalised or slerped).
template <class Lerp>
std::array<double, 4> sample_raw(const Track& track, double t, int components, Lerp lerp) {
  const std::vector<Key>& keys = track.keys;
  if (keys.empty()) return {0, 0, 0, 1};
  if (!(t > keys.front().time)) return keys.front().value;
  if (t >= keys.back().time) return keys.back().value;
  const std::size_t k = segment(keys, t);
  const Key& a = keys[k];
  const Key& b = keys[k + 1];
  const double u = (t - a.time) / (b.time - a.time);
  switch (track.interpolation) {
    case Interpolation::step:
      return a.value;
    case Interpolation::linear:
      return lerp(a.value, b.value, u);
    case Interpolation::cubic:
      return hermite(a, b, u, components);
  }
  return a.value;
}

}  // namespace

Mat4 to_matrix(const Trs& trs) {
  Mat4 m = to_matrix(normalized(trs.rotation));
  for (int r = 0; r < 3; ++r) {
    m.m[r][0] *= trs.scale.x;
    m.m[r][1] *= trs.scale.y;
    m.m[r][2] *= trs.scale.z;
  }
  m.m[0][3] = trs.translation.x;
  m.m[1][3] = trs.translation.y;
  m.m[2][3] = trs.translation.z;
  return m;
}

Status check_track(const Track& track) {
  if (track.keys.empty()) return make_error("a track needs at least one key");
  for (std::size_t k = 0; k < track.keys.size(); ++k) {
    const Key& key = track.keys[k];
    const std::string at = "keys[" + std::to_string(k) + "]: ";
    if (!std::isfinite(key.time) || key.time < 0)
      return make_error(at + "time must be a finite number >= 0");
    if (k > 0 && !(key.time > track.keys[k - 1].time))
      return make_error(at + "times must increase strictly");
    if (!finite4(key.value) || !finite4(key.in_tangent) || !finite4(key.out_tangent))
      return make_error(at + "values and tangents must be finite");
    if (track.path == TrackPath::rotation) {
      const Quat q = as_quat(key.value);
      if (!(norm(q) > 0)) return make_error(at + "a rotation must not be the zero quaternion");
    }
  }
  return {};
}

void set_catmull_rom_tangents(Track& track) {
  if (track.interpolation != Interpolation::cubic) return;
  std::vector<Key>& keys = track.keys;
  const std::size_t n = keys.size();
  if (n < 2) return;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t lo = k == 0 ? 0 : k - 1;
    const std::size_t hi = k + 1 == n ? k : k + 1;
    const double dt = keys[hi].time - keys[lo].time;
    for (int c = 0; c < 4; ++c) {
      const double slope = (keys[hi].value[c] - keys[lo].value[c]) / dt;
      keys[k].in_tangent[c] = slope;
      keys[k].out_tangent[c] = slope;
    }
  }
}

Vec3d sample_vector(const Track& track, double t) {
  return as_vec(sample_raw(track, t, 3, [](const auto& a, const auto& b, double u) {
    std::array<double, 4> r{};
    for (int c = 0; c < 3; ++c)
      r[c] = a[c] + u * (b[c] - a[c]);
    return r;
  }));
}

Quat sample_rotation(const Track& track, double t) {
  const auto raw = sample_raw(track, t, 4, [](const auto& a, const auto& b, double u) {
    const Quat q = slerp(normalized(as_quat(a)), normalized(as_quat(b)), u);
    return std::array<double, 4>{q.x, q.y, q.z, q.w};
  });
  return normalized(as_quat(raw));
}

double end_time(const Clip& clip) {
  double end = 0;
  for (const Track& track : clip.tracks)
    if (!track.keys.empty()) end = std::max(end, track.keys.back().time);
  return end;
}

Status check_clip(const Clip& clip) {
  for (std::size_t k = 0; k < clip.tracks.size(); ++k)
    if (Status s = check_track(clip.tracks[k]); !s)
      return make_error("tracks[" + std::to_string(k) + "]: " + s.message());
  if (!std::isfinite(clip.start)) return make_error("start must be finite");
  if (!std::isfinite(clip.duration) || clip.duration < 0)
    return make_error("duration must be a finite number >= 0");
  if (!std::isfinite(clip.speed) || !(clip.speed > 0))
    return make_error("speed must be a finite number > 0");
  if (clip.loop != Loop::once && !(clip.duration > 0))
    return make_error("a looping clip needs a duration > 0");
  return {};
}

double clip_time(const Clip& clip, double scene_time) {
  const double local = (scene_time - clip.start) * clip.speed;
  if (!(local > 0)) return 0;
  // Without a duration a clip lasts until its last key.
  const double d = clip.duration > 0 ? clip.duration : end_time(clip);
  switch (clip.loop) {
    case Loop::once:
      return std::min(local, d);
    case Loop::repeat: {
      if (!(d > 0)) return 0;
      const double r = std::fmod(local, d);
      return r;
    }
    case Loop::ping_pong: {
      if (!(d > 0)) return 0;
      const double r = std::fmod(local, 2 * d);
      return r <= d ? r : 2 * d - r;
    }
  }
  return 0;
}

void apply_clip(const Clip& clip, double scene_time, std::vector<Trs>& pose) {
  const double t = clip_time(clip, scene_time);
  for (const Track& track : clip.tracks) {
    if (track.node < 0 || std::size_t(track.node) >= pose.size() || track.keys.empty()) continue;
    Trs& trs = pose[std::size_t(track.node)];
    switch (track.path) {
      case TrackPath::translation:
        trs.translation = sample_vector(track, t);
        break;
      case TrackPath::rotation:
        trs.rotation = sample_rotation(track, t);
        break;
      case TrackPath::scale:
        trs.scale = sample_vector(track, t);
        break;
    }
  }
}

}  // namespace rastrum::anim
