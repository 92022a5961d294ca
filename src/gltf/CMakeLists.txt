rastrum_module(gltf SOURCES import.cpp DEPS rastrum_core rastrum_render3d rastrum_anim
  PRIVATE_DEPS TinyGLTF::TinyGLTF)
