# ssl_check_layering(<layers>)
#
# <layers>: a list of "module:dep dep …" entries (engine/CMakeLists.txt).
# Fails the configure step when ssl_<module> links another engine module
# that is not among its deps, or when one of its sources includes a header
# of such a module ("vision/…" from sim is fine, "sim/…" from vision is not).
# The modules' deps form a DAG by construction (each lists only modules
# before it), so a wrong-way dependency can only appear as one of these.
function(ssl_check_layering)
    set(modules "")
    foreach(layer IN LISTS ARGN)
        string(REPLACE ":" ";" parts "${layer}")
        list(GET parts 0 m)
        list(APPEND modules ${m})
    endforeach()
    foreach(layer IN LISTS ARGN)
        string(REPLACE ":" ";" parts "${layer}")
        list(GET parts 0 module)
        set(allowed "")
        list(LENGTH parts n)
        if(n GREATER 1)
            list(GET parts 1 deps)
            string(REPLACE " " ";" allowed "${deps}")
        endif()
        # Links.
        get_target_property(libs ssl_${module} LINK_LIBRARIES)
        get_target_property(ilibs ssl_${module} INTERFACE_LINK_LIBRARIES)
        foreach(lib IN LISTS libs ilibs)
            if(lib MATCHES "^ssl_(.+)$")
                set(dep "${CMAKE_MATCH_1}")
                if(dep IN_LIST modules AND NOT dep IN_LIST allowed)
                    message(FATAL_ERROR "layering: engine module '${module}' must not depend on '${dep}' "
                                        "(allowed: ${allowed}); see SSL_ENGINE_LAYERS in engine/CMakeLists.txt")
                endif()
            endif()
        endforeach()
        # Includes.
        get_target_property(sources ssl_${module} SOURCES)
        foreach(src IN LISTS sources)
            if(NOT src MATCHES "\\.(h|cpp)$" OR NOT EXISTS "${src}")
                continue()
            endif()
            file(STRINGS "${src}" lines REGEX "^#include \"[a-z]+/")
            foreach(line IN LISTS lines)
                string(REGEX REPLACE "^#include \"([a-z]+)/.*" "\\1" dep "${line}")
                if(dep IN_LIST modules AND NOT dep STREQUAL module AND NOT dep IN_LIST allowed)
                    message(FATAL_ERROR "layering: ${src} (module '${module}') includes '${line}'; "
                                        "'${module}' may use only: ${allowed}")
                endif()
            endforeach()
        endforeach()
    endforeach()
endfunction()
