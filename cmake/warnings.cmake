# ivrl_set_warnings(target): our warning policy, applied to our own targets only.
function(ivrl_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                           -Wold-style-cast -Woverloaded-virtual)
  if(IVRL_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
