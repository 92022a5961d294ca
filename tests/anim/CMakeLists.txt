# Tests of the anim module.
