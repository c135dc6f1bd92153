# Every figure `orowan reduce` promises (reduce/figures/orowan_figures.py, docs/reduce.md) exists
# in PNG and PDF and is non-empty, and the CSV table has a header and rows.
# Usage: cmake -DDIRECTORY=dir -DCSV=file [-DEMPTY_TABLE=ON] -P check_figures.cmake
# (EMPTY_TABLE: the CSV is expected to hold the header only).
set(figures
  stress_strain shear_stress_vs_rate deficit_vs_rate friction_vs_velocity_ratio
  scaled_deficit_vs_velocity_ratio friction_vs_inertial_number friction_and_damping
  plateau_fit empirical_fit configuration core_trajectory orowan_ratio)
set(missing "")
foreach(figure ${figures})
  foreach(extension png pdf)
    set(file ${DIRECTORY}/${figure}.${extension})
    if(NOT EXISTS ${file})
      list(APPEND missing "${figure}.${extension} (missing)")
    else()
      file(SIZE ${file} size)
      # A PNG of a drawn figure is well above 1 kB; an empty PDF page is ~1 kB.
      if(size LESS 2000)
        list(APPEND missing "${figure}.${extension} (only ${size} bytes)")
      endif()
    endif()
  endforeach()
endforeach()
if(missing)
  message(FATAL_ERROR "figures in ${DIRECTORY}: ${missing}")
endif()
file(STRINGS ${CSV} lines)
list(LENGTH lines line_count)
list(GET lines 0 header)
if(EMPTY_TABLE)
  set(rows_ok TRUE)
  if(NOT line_count EQUAL 1)
    set(rows_ok FALSE)
  endif()
else()
  set(rows_ok TRUE)
  if(line_count LESS 2)
    set(rows_ok FALSE)
  endif()
endif()
if(NOT rows_ok OR NOT header MATCHES "^id,run_row,.*,mu_b,")
  message(FATAL_ERROR "${CSV}: expected a header with id, run_row, ..., mu_b and "
                      "${line_count} lines is wrong (EMPTY_TABLE=${EMPTY_TABLE})")
endif()
list(LENGTH figures count)
message(STATUS "all ${count} figures present in PNG and PDF; ${CSV}: ${line_count} lines")
