// Test support: appends typed arrays to a tinygltf::Model's first buffer as buffer views
// and accessors, so tests can build glTF files in code.
#pragma once

#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include <tiny_gltf.h>

namespace rastrum::gltf::testing {

// Appends `count` elements of `type` (TINYGLTF_TYPE_*) made of `component`
// (TINYGLTF_COMPONENT_TYPE_*) from `data` to buffer 0, in a buffer view of its own;
// returns the new accessor's index.
inline int add_accessor(tinygltf::Model& m, const void* data, std::size_t bytes, int component,
                        int type, std::size_t count, bool normalized = false) {
  if (m.buffers.empty()) m.buffers.emplace_back();
  auto& buf = m.buffers[0].data;
  while (buf.size() % 4 != 0)
    buf.push_back(0);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = buf.size();
  view.byteLength = bytes;
  const auto* p = static_cast<const unsigned char*>(data);
  buf.insert(buf.end(), p, p + bytes);
  m.bufferViews.push_back(view);
  tinygltf::Accessor a;
  a.bufferView = int(m.bufferViews.size()) - 1;
  a.byteOffset = 0;
  a.componentType = component;
  a.type = type;
  a.count = count;
  a.normalized = normalized;
  m.accessors.push_back(a);
  return int(m.accessors.size()) - 1;
}

template <class T>
int add_array(tinygltf::Model& m, const std::vector<T>& values, int component, int type,
              int components, bool normalized = false) {
  return add_accessor(m, values.data(), values.size() * sizeof(T), component, type,
                      values.size() / std::size_t(components), normalized);
}

inline int add_floats(tinygltf::Model& m, const std::vector<float>& values, int type,
                      int components) {
  return add_array(m, values, TINYGLTF_COMPONENT_TYPE_FLOAT, type, components);
}

// The model as .gltf text (buffers embedded as data: URIs) or as .glb bytes.
inline std::string write_model(const tinygltf::Model& m, bool binary) {
  tinygltf::TinyGLTF writer;
  std::ostringstream out;
  writer.WriteGltfSceneToStream(&m, out, !binary, binary);
  return out.str();
}

}  // namespace rastrum::gltf::testing
