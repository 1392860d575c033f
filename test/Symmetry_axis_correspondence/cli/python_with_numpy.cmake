# Sets `python` to the first of the interpreters PYTHONS ("|"-separated) that has numpy, or to ""
# when none has (the including script then prints its "skipped: ..." line).
set(python "")
string(REPLACE "|" ";" candidates "${PYTHONS}")
foreach(p IN LISTS candidates)
  if(p AND EXISTS "${p}")
    execute_process(COMMAND "${p}" -c "import numpy" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
    if(rc EQUAL 0)
      set(python "${p}")
      break()
    endif()
  endif()
endforeach()
