# Strict warnings for the project's own targets (not for consumers of the package).
# -Wno-restrict: GCC 12 reports false positives inside libstdc++'s
# std::string concatenation at -O2 (GCC bug 105651), which -Werror would
# turn into build failures on Debian 12's compiler.
function(ganglion_strict_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror
    $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
endfunction()
