cmake_minimum_required(VERSION 3.18)
project(loadhq VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 17)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

# Warnings are errors in CI and scripts/test.sh, never forced on a user or packager.
option(LOADHQ_WERROR "Treat warnings as errors" OFF)
option(LOADHQ_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(LOADHQ_TESTS "Build the cmocka test suite" ON)
option(LOADHQ_FUZZ "Build the libFuzzer harness (needs clang)" OFF)

add_compile_options(-Wall -Wextra -Wshadow -Wstrict-prototypes -Wmissing-prototypes)
if(LOADHQ_WERROR)
  add_compile_options(-Werror)
endif()
if(LOADHQ_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(LOADHQ_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link) # coverage for the whole library
endif()
add_compile_definitions(_POSIX_C_SOURCE=200809L)

find_package(PkgConfig REQUIRED)
pkg_check_modules(FYAML REQUIRED IMPORTED_TARGET libfyaml)
pkg_check_modules(GSL REQUIRED IMPORTED_TARGET gsl)
pkg_check_modules(LAPACKE REQUIRED IMPORTED_TARGET lapacke)
pkg_check_modules(OPENBLAS REQUIRED IMPORTED_TARGET openblas)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)

# The library, layer by layer (docs/architecture.md): each folder includes
# only the folders above it in this list (scripts/check-layers.sh).
set(LOADHQ_CORE      src/core/error.c src/core/text.c src/core/units.c src/core/table.c
                     src/core/compat.c)
set(LOADHQ_IO        src/io/file_io.c src/io/yaml_reader.c)
set(LOADHQ_MODEL     src/model/aircraft.c src/model/fcs_reader.c src/model/aero.c
                     src/model/report_config.c)
set(LOADHQ_TRIM      src/trim/trim.c)
set(LOADHQ_LINEAR    src/linear/linear_model.c src/linear/augmentation.c
                     src/linear/matrix_exponential.c)
set(LOADHQ_ANALYSIS  src/analysis/point.c src/analysis/modes.c src/analysis/eigenvectors.c
                     src/analysis/transfer_functions.c src/analysis/hq_parameters.c
                     src/analysis/time_response.c src/analysis/input_history.c
                     src/analysis/flight_test.c)
set(LOADHQ_NONLINEAR src/nonlinear/nonlinear_model.c src/nonlinear/nonlinear_fcs.c
                     src/nonlinear/nonlinear_sim.c)
set(LOADHQ_CRITERIA  src/criteria/mil_f_8785c.c)
set(LOADHQ_PLOT      src/plot/figures.c)
set(LOADHQ_REPORT    src/report/report.c src/report/report_folder.c src/report/report_html.c
                     src/report/report_sections.c src/report/report_eigvec.c
                     src/report/report_flighttest.c src/report/report_hq.c)
add_library(loadhq
  ${LOADHQ_CORE} ${LOADHQ_IO} ${LOADHQ_MODEL} ${LOADHQ_TRIM} ${LOADHQ_LINEAR}
  ${LOADHQ_ANALYSIS} ${LOADHQ_NONLINEAR} ${LOADHQ_CRITERIA} ${LOADHQ_PLOT} ${LOADHQ_REPORT}
)
target_include_directories(loadhq PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(loadhq PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(loadhq PUBLIC PkgConfig::FYAML PkgConfig::GSL PkgConfig::LAPACKE PkgConfig::OPENBLAS PkgConfig::PLPLOT m)

add_executable(loadhq_cli
  cli/main.c
  cli/args.c
  cli/jsonout.c
  cli/escape.c
  cli/cmd_trim.c
  cli/cmd_linearize.c
  cli/cmd_modes.c
  cli/cmd_gains.c
  cli/cmd_eigvec.c
  cli/cmd_tf.c
  cli/cmd_bode.c
  cli/cmd_hqparams.c
  cli/cmd_sim.c
  cli/cmd_hq.c
  cli/cmd_flighttest.c
  cli/cmd_report.c
  cli/cmd_nl.c
)
set_target_properties(loadhq_cli PROPERTIES OUTPUT_NAME loadhq)
target_link_libraries(loadhq_cli PRIVATE loadhq)
target_compile_definitions(loadhq_cli PRIVATE LOADHQ_DATADIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

add_executable(bench_pipeline bench/pipeline.c)
target_link_libraries(bench_pipeline PRIVATE loadhq)
add_executable(bench_freqresp bench/freqresp.c)
target_link_libraries(bench_freqresp PRIVATE loadhq)
add_executable(bench_sim bench/sim.c)
target_link_libraries(bench_sim PRIVATE loadhq)
add_executable(bench_nlsim bench/nlsim.c)
target_link_libraries(bench_nlsim PRIVATE loadhq)

if(LOADHQ_FUZZ)
  add_executable(fuzz_aircraft tests/fuzz/fuzz_aircraft.c)
  target_compile_options(fuzz_aircraft PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_aircraft PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_aircraft PRIVATE loadhq)
endif()

if(LOADHQ_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
