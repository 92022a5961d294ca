rastrum_module(core SOURCES image.cpp)
