# Generates C++ parsers from grammar/*.g4 into the build tree with the Debian `antlr4` wrapper.
# (Debian's antlr4-generator helper runs `java -jar antlr4.jar`, which lacks its classpath there.)
find_program(KSE_ANTLR4_TOOL antlr4)
if(NOT KSE_ANTLR4_TOOL)
  message(FATAL_ERROR "kse: the ANTLR tool `antlr4` was not found; install it with `apt-get install antlr4` (Debian 12: 4.7.2)")
endif()
find_package(Java COMPONENTS Runtime)
if(NOT Java_FOUND)
  message(FATAL_ERROR "kse: Java is required to run the ANTLR tool; install it with `apt-get install default-jre-headless`")
endif()
find_package(antlr4-runtime CONFIG)
if(NOT antlr4-runtime_FOUND)
  message(FATAL_ERROR "kse: the ANTLR C++ runtime was not found; install it with `apt-get install libantlr4-runtime-dev` (Debian 12: 4.9)")
endif()
if(NOT ANTLR_VERSION VERSION_EQUAL 4.9)
  message(WARNING "kse: tested with the ANTLR 4.9 C++ runtime, found ${ANTLR_VERSION}")
endif()
execute_process(COMMAND ${KSE_ANTLR4_TOOL} OUTPUT_VARIABLE _kse_antlr_banner ERROR_VARIABLE _kse_antlr_banner)
string(REGEX MATCH "Version [0-9.]+" KSE_ANTLR4_TOOL_VERSION "${_kse_antlr_banner}")
message(STATUS "kse: ANTLR tool ${KSE_ANTLR4_TOOL_VERSION}, C++ runtime ${ANTLR_VERSION}")

# kse_antlr_grammar(<Name>): grammar/<Name>.g4 -> <Name>Lexer/<Name>Parser/<Name>Visitor sources,
# appended to KSE_GRAMMAR_SOURCES in the caller's scope.
function(kse_antlr_grammar name)
  set(src ${PROJECT_SOURCE_DIR}/grammar/${name}.g4)
  set(out ${PROJECT_BINARY_DIR}/grammar/${name})
  set(generated
    ${out}/${name}Lexer.cpp ${out}/${name}Parser.cpp
    ${out}/${name}Visitor.cpp ${out}/${name}BaseVisitor.cpp)
  add_custom_command(
    OUTPUT ${generated}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${out}
    COMMAND ${KSE_ANTLR4_TOOL} -Dlanguage=Cpp -visitor -no-listener -package kse_grammar
            -o ${out} -Xexact-output-dir ${src}
    DEPENDS ${src}
    COMMENT "ANTLR: generating the ${name} parser"
    VERBATIM)
  set(KSE_GRAMMAR_SOURCES ${KSE_GRAMMAR_SOURCES} ${generated} PARENT_SCOPE)
  set(KSE_GRAMMAR_INCLUDES ${KSE_GRAMMAR_INCLUDES} ${out} PARENT_SCOPE)
endfunction()
