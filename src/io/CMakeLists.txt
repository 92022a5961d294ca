rastrum_module(io SOURCES png.cpp DEPS rastrum_core PRIVATE_DEPS PkgConfig::SPNG PkgConfig::ZLIB)
