# Links an executable against the static archives Debian ships for the heavy dependencies
# (Ceres and its chain: glog, gflags, SuiteSparse, CXSparse, LAPACK/BLAS; yaml-cpp, expat,
# SUNDIALS) and libstdc++/libgcc, instead of their shared objects. Measured on `flightsim trim`
# (docs/performance.md): the dynamic loader spent most of a short process resolving about 16,000
# symbols across 28 shared objects, and OpenBLAS started a thread pool in a constructor. Static
# archives are resolved when the program is linked, and BLAS/LAPACK come from ATLAS's serial
# archives, which have no constructor (Ceres's DENSE_QR of the trim runs on Eigen; LAPACK is only
# linked, never called).
#
# The archives are listed before the shared objects the imported targets bring, so they satisfy
# every reference; with --as-needed the shared objects then add no DT_NEEDED entry. Left shared:
# libc, libm, METIS (Debian has no libmetis.a), libunwind and liblzma (its static archive is not
# position-independent), libgomp.
#
# Shared libraries (the Python module) never use this: Debian's archives are not all -fPIC.

set(FLIGHTSIM_STATIC_ARCHIVES "")
set(FLIGHTSIM_STATIC_DEPS_FOUND FALSE)

if(FLIGHTSIM_STATIC_DEPS)
  set(_multiarch_dir "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}")
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libgfortran.a
                  OUTPUT_VARIABLE _gfortran OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libquadmath.a
                  OUTPUT_VARIABLE _quadmath OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libgcc_eh.a
                  OUTPUT_VARIABLE FLIGHTSIM_GCC_EH OUTPUT_STRIP_TRAILING_WHITESPACE)
  # In link order: each archive before the ones it needs.
  set(_archives
      libceres.a libglog.a libgflags.a libspqr.a libcholmod.a libccolamd.a libcamd.a
      libcolamd.a libamd.a libsuitesparseconfig.a libcxsparse.a atlas/liblapack.a
      atlas/libblas.a libf77blas.a libatlas.a libyaml-cpp.a libexpat.a libsundials_cvode.a
      libsundials_nvecserial.a libsundials_sunlinsoldense.a libsundials_sunmatrixdense.a)
  set(_missing "")
  foreach(_archive IN LISTS _archives)
    if(EXISTS "${_multiarch_dir}/${_archive}")
      list(APPEND FLIGHTSIM_STATIC_ARCHIVES "${_multiarch_dir}/${_archive}")
    else()
      list(APPEND _missing ${_archive})
    endif()
  endforeach()
  foreach(_archive IN ITEMS "${_gfortran}" "${_quadmath}" "${FLIGHTSIM_GCC_EH}")
    if(IS_ABSOLUTE "${_archive}" AND EXISTS "${_archive}")
      list(APPEND FLIGHTSIM_STATIC_ARCHIVES "${_archive}")
    else()
      list(APPEND _missing "${_archive}")
    endif()
  endforeach()
  find_library(FLIGHTSIM_METIS_LIBRARY NAMES metis libmetis.so.5)
  find_library(FLIGHTSIM_UNWIND_LIBRARY NAMES unwind)
  if(NOT FLIGHTSIM_METIS_LIBRARY OR NOT FLIGHTSIM_UNWIND_LIBRARY)
    list(APPEND _missing "libmetis.so or libunwind.so")
  endif()
  if(_missing)
    message(STATUS "flightsim: static dependencies unavailable (missing ${_missing}); "
                   "executables link the shared libraries")
  else()
    set(FLIGHTSIM_STATIC_DEPS_FOUND TRUE)
    message(STATUS "flightsim: executables link the dependencies' static archives")
  endif()
endif()

# flightsim_link_static_dependencies(<executable>): the archives above right after the
# executable's own libraries, libstdc++ and libgcc static. C++ exceptions are unwound by GCC's
# own unwinder (libgcc_eh.a, the last of the archives, made to define _Unwind_RaiseException
# before libunwind.so is seen): libunwind.so, which glog needs for its stack traces, exports the
# same _Unwind_* entry points, and with it every throw blocked signals frame by frame and took a
# lock the threads of a sweep shared (a point without trim cost 6 times a trimmed one).
function(flightsim_link_static_dependencies target)
  if(NOT FLIGHTSIM_STATIC_DEPS_FOUND)
    return()
  endif()
  target_link_libraries(${target} PRIVATE ${FLIGHTSIM_STATIC_ARCHIVES} ${FLIGHTSIM_METIS_LIBRARY}
                                          ${FLIGHTSIM_UNWIND_LIBRARY} gomp)
  target_link_options(${target} PRIVATE -static-libstdc++ -static-libgcc LINKER:--as-needed
                      LINKER:--undefined=_Unwind_RaiseException)
endfunction()
