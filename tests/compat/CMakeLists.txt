# Compatibility of the snapshot layout with Python readers: compat_write_samples writes sample 2-D and 3-D
# output directories (two snapshots, their .xmf and snapshots.xmf each, and two with faults) and
# check_snapshot.py checks them with Debian's h5py. The same script checks real output:
# /usr/bin/python3 tests/compat/check_snapshot.py OUT_DIR
add_executable(compat_write_samples write_samples.cpp)
target_link_libraries(compat_write_samples PRIVATE disph_io disph_warnings HDF5::HDF5)

set(_samples ${CMAKE_CURRENT_BINARY_DIR}/samples)
set(_check ${CMAKE_CURRENT_SOURCE_DIR}/check_snapshot.py)
# Debian's interpreter, which has python3-h5py and python3-numpy; never a python3 found first on PATH.
set(DISPH_SYSTEM_PYTHON /usr/bin/python3)

add_test(NAME compat.write_samples COMMAND compat_write_samples ${_samples})
set_tests_properties(compat.write_samples PROPERTIES FIXTURES_SETUP disph_compat_samples LABELS compat)

foreach(_dim 2d 3d)
  add_test(NAME compat.h5py_${_dim} COMMAND ${DISPH_SYSTEM_PYTHON} ${_check} ${_samples}/${_dim})
  set_tests_properties(compat.h5py_${_dim} PROPERTIES FIXTURES_REQUIRED disph_compat_samples LABELS compat
                       TIMEOUT 120)
endforeach()

# The checker must not pass a directory with a missing unit attribute and a dangling XDMF DataItem.
add_test(NAME compat.h5py_finds_faults COMMAND ${DISPH_SYSTEM_PYTHON} ${_check} ${_samples}/broken)
set_tests_properties(compat.h5py_finds_faults PROPERTIES FIXTURES_REQUIRED disph_compat_samples LABELS compat
                     TIMEOUT 120 PASS_REGULAR_EXPRESSION "U_L exponent.*NoSuchDataset|NoSuchDataset.*U_L exponent")

# Nor one that yt would not open with its SWIFT frontend: the older /Header Code and no /RuntimePars.
add_test(NAME compat.h5py_finds_yt_faults COMMAND ${DISPH_SYSTEM_PYTHON} ${_check} ${_samples}/broken-for-yt)
set_tests_properties(compat.h5py_finds_yt_faults PROPERTIES FIXTURES_REQUIRED disph_compat_samples LABELS compat
                     TIMEOUT 120 PASS_REGULAR_EXPRESSION "Code is 'disph', expected \"SWIFT\".*RuntimePars: missing group")

find_program(DISPH_XMLLINT xmllint)
if(DISPH_XMLLINT)
  set(_xmf)
  foreach(_dim 2d 3d)
    list(APPEND _xmf ${_samples}/${_dim}/snapshot_0000.xmf ${_samples}/${_dim}/snapshot_0001.xmf
                     ${_samples}/${_dim}/snapshots.xmf)
  endforeach()
  add_test(NAME compat.xmllint COMMAND ${DISPH_XMLLINT} --noout ${_xmf})
  set_tests_properties(compat.xmllint PROPERTIES FIXTURES_REQUIRED disph_compat_samples LABELS compat)
endif()

# yt itself on real snapshots of the iron–silicate scene, 2-D and 3-D: yt.load picks the SWIFT frontend, the
# fields carry their units, and a ParticlePlot and a slice or projection are drawn (yt_load.py). Fails, with a
# message, where /usr/bin/python3 has no yt. ParaView's XDMF reader is tried where pvpython is installed.
set(_spacing_2d 10000)  # 20 x 40 particles
set(_spacing_3d 20000)  # 10 x 10 x 20
foreach(_dim 2d 3d)
  add_test(NAME compat.yt_${_dim}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/yt_snapshots.sh $<TARGET_FILE:disph-run> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/yt-${_dim} rti-iron-silicate-${_dim}.json
                   --set /regions/0/spacing=${_spacing_${_dim}} --set /regions/1/spacing=${_spacing_${_dim}}
                   --set /stop/steps=3)
  set_tests_properties(compat.yt_${_dim} PROPERTIES LABELS compat TIMEOUT 300)
endforeach()
