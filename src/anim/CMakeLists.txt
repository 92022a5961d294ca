rastrum_module(anim SOURCES quaternion.cpp keyframes.cpp skinning.cpp
  DEPS rastrum_core rastrum_render3d)
