# Strict warnings for the project's own targets (not for consumers of the package).
function(ganglion_strict_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror)
endfunction()
