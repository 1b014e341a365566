# check_scores.cmake: runs wumpsim -quiet and checks the final average and the deaths.
#   -DPROGRAM=wumpsim_hunter -DARGS="-trials|1000|-seed|1|-quiet" -DWORKDIR=dir
#   -DMIN_AVERAGE=310 [-DMAX_DEATHS=0]
string(REPLACE "|" ";" args "${ARGS}")
execute_process(COMMAND ${PROGRAM} ${args} WORKING_DIRECTORY ${WORKDIR}
  OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc TIMEOUT 60)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "exit status ${rc}: ${out}${err}")
endif()
if(NOT out MATCHES "All trials completed: Average score for all trials = ([-0-9.e+]+)\n")
  message(FATAL_ERROR "no final average in:\n${out}")
endif()
set(average ${CMAKE_MATCH_1})
# A try that scores -1001 or less died (the hunter never makes 1000 moves); wins score > 0.
string(REGEX MATCHALL "Score = -1[0-9][0-9][0-9]\n" deaths "${out}")
string(REGEX MATCHALL "Score = [1-9][0-9]*\n" wins "${out}")
list(LENGTH deaths death_count)
list(LENGTH wins win_count)
message(STATUS "average ${average}, wins ${win_count}, deaths ${death_count}")
if(average LESS MIN_AVERAGE)
  message(FATAL_ERROR "average ${average} is below the floor ${MIN_AVERAGE}")
endif()
if(DEFINED MAX_DEATHS AND death_count GREATER MAX_DEATHS)
  message(FATAL_ERROR "${death_count} deaths (at most ${MAX_DEATHS})")
endif()
if(DEFINED MIN_WINS AND win_count LESS MIN_WINS)
  message(FATAL_ERROR "${win_count} wins (at least ${MIN_WINS})")
endif()
