# kse_warnings: the warning set every first-party target links (never generated or third-party code).
add_library(kse_warnings INTERFACE)
target_compile_options(kse_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wold-style-cast -Wnon-virtual-dtor
  -Wextra-semi -Wimplicit-fallthrough)
if(KSE_WERROR)
  target_compile_options(kse_warnings INTERFACE -Werror)
endif()
