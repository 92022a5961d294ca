# Tests of the anim module.
rastrum_test(anim_quaternion_tests SOURCES quaternion_test.cpp LIBS rastrum::anim)
rastrum_test(anim_keyframes_tests SOURCES keyframes_test.cpp LIBS rastrum::anim)
rastrum_test(anim_skinning_tests SOURCES skinning_test.cpp LIBS rastrum::anim)
