# Build settings of omnitopo's own targets, applied in one place after every folder has been added.
#
# omnitopo_options (warnings, invariant checks, contract policy, sanitizers) is linked PRIVATE into each of
# our libraries and executables, behind $<BUILD_INTERFACE:>, so none of it reaches a consumer of the
# installed package. Consumers see only what they need: the include root and the libraries' own links.

# Every buildsystem target defined in `dir` and the folders below it.
function(omnitopo_targets_in dir out)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub IN LISTS subdirs)
    omnitopo_targets_in(${sub} below)
    list(APPEND targets ${below})
  endforeach()
  set(${out} ${targets} PARENT_SCOPE)
endfunction()

# Links omnitopo_options PRIVATE into every compiled target of the project.
function(omnitopo_apply_options)
  omnitopo_targets_in(${PROJECT_SOURCE_DIR} targets)
  foreach(t IN LISTS targets)
    get_target_property(type ${t} TYPE)
    if(type MATCHES "^(STATIC_LIBRARY|SHARED_LIBRARY|MODULE_LIBRARY|OBJECT_LIBRARY|EXECUTABLE)$")
      target_link_libraries(${t} PRIVATE $<BUILD_INTERFACE:omnitopo_options>)
    endif()
  endforeach()
endfunction()
