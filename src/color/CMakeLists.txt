rastrum_module(color SOURCES models.cpp lab8.cpp perception.cpp DEPS rastrum_core)
