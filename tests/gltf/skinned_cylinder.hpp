// Test support: a skinned cylinder with two bones bending at an elbow, and its `bend`
// animation, as a glTF model.
#pragma once

#include <tiny_gltf.h>

namespace rastrum::gltf::testing {

// A tube along +y (radius 0.3, length 2, 16 sides, 20 rings of vertices) with normals;
// joints "upper" at the origin and "lower" at y = 1 (a child of "upper"); weights blend
// smoothly from "upper" to "lower" between y = 0.6 and y = 1.4. The animation "bend"
// turns "lower" about z from 0 to 90 degrees over 2 s and back by 4 s (LINEAR). Nodes:
// 0 "cylinder" (mesh 0, skin 0), 1 "upper", 2 "lower"; the scene holds 0 and 1.
tinygltf::Model make_skinned_cylinder();

inline constexpr int kCylinderSides = 16;
inline constexpr int kCylinderRings = 20;
inline constexpr double kCylinderRadius = 0.3;
inline constexpr double kCylinderLength = 2;

// The weight of joint "lower" at height y.
double cylinder_lower_weight(double y);

}  // namespace rastrum::gltf::testing
