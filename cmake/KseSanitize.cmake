# KSE_SANITIZE=address,undefined (or thread) instruments every target, generated ones included.
set(KSE_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined or thread")
if(KSE_SANITIZE)
  add_compile_options(-fsanitize=${KSE_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${KSE_SANITIZE})
endif()
