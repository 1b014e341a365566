# The UT Austin Villa base-code profile: profile.yaml, the header-only glue base in include/, tests.
# The base code itself is never part of the build (docs/frameworks/utaustinvilla.md).
if(KSE_BUILD_TESTS)
  add_subdirectory(tests)
endif()
