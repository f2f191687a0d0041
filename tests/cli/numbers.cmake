# Numeric options (README "What happens on bad input"): NaN, inf, a text that is not a
# whole number, and values past the option's range or its type's are refused with the
# range, before anything runs.
set(_num_dem ${CMAKE_CURRENT_SOURCE_DIR}/cases/dem_small.toml)
set(_num_unc ${EXAMPLES}/uncertainty_paper_type2.toml)
function(rockshed_number_refused name regex)
  rockshed_expect_failure("cli: numeric option ${name} is refused with its range" "${regex}"
    COMMAND $<TARGET_FILE:rockshed> ${ARGN})
endfunction()
rockshed_number_refused("snapshot-ms NaN" "--snapshot-ms: must be a finite number > 0 and <= 1e\\+06 ms, got nan"
  dem impact ${_num_dem} --snapshot-ms nan)
rockshed_number_refused("snapshot-ms inf" "--snapshot-ms: must be a finite number > 0 and <= 1e\\+06 ms, got inf"
  dem impact ${_num_dem} --snapshot-ms inf)
rockshed_number_refused("snapshot-ms 0" "--snapshot-ms: 0 is out of range: > 0 and <= 1e\\+06 ms"
  dem impact ${_num_dem} --snapshot-ms 0)
rockshed_number_refused("target-wave-speed NaN" "--target-wave-speed: must be a finite number > 0 and <= 10000 m/s, got nan"
  dem calibrate ${_num_dem} --target-wave-speed nan)
rockshed_number_refused("target-wave-speed 1e300" "--target-wave-speed: 1e300 is out of range"
  dem calibrate ${_num_dem} --target-wave-speed 1e300)
rockshed_number_refused("wave-speed fit --at inf" "--at: must be a finite number >= 0 and <= 200 %, got inf"
  wave-speed fit ${PROJECT_SOURCE_DIR}/data/seed_paper_table2.csv --material sand --at inf)
rockshed_number_refused("samples 1e4 is not a whole number" "--sample-count: must be a whole number from 1000 to 10000000, got 1e4"
  uncertainty ${_num_unc} -n 1e4)
rockshed_number_refused("seed past its type" "--seed: 18446744073709551617 is out of range: a whole number from 0 to 9223372036854775807"
  uncertainty ${_num_unc} --seed 18446744073709551617)
rockshed_number_refused("jobs past unsigned" "--jobs: 4294967297 is out of range: a whole number from 1 to 4096"
  uncertainty ${_num_unc} -j 4294967297)
rockshed_number_refused("dem bench steps 1e9" "--steps: must be a whole number from 1 to 100000000, got 1e9"
  dem bench --steps 1e9)
rockshed_number_refused("bench repeats 2.5" "--repeats: must be a whole number from 1 to 100000, got 2.5"
  bench ${EXAMPLES}/paper_5_2_type2.toml --repeats 2.5)
rockshed_number_refused("check seeds 101" "--seeds: 101 is out of range: a whole number from 1 to 100"
  check ${_num_dem} --seeds 101)

# Sizes (README "What happens on bad input"): an input that drives a size past its bound
# is refused before anything is allocated, with the bound and the key. "Before anything is
# allocated" is checked by memory, not by time: the command runs with its address space
# capped at 1 GB (prlimit, util-linux), so a program that allocated the waveform or the discs
# first would die of bad_alloc instead of printing the bound. Sanitizer builds reserve
# terabytes of shadow memory, so there the cap is left out and only the message is checked.
# The TIMEOUT guards against a hang only; speed is measured by bench/, not by tests.
find_program(ROCKSHED_PRLIMIT prlimit)
set(_size_cap "")
if(ROCKSHED_PRLIMIT AND NOT ROCKSHED_SANITIZE)
  set(_size_cap ${ROCKSHED_PRLIMIT} --as=1000000000 --)
endif()
function(rockshed_size_refused name regex)
  rockshed_expect_failure("cli: size bound ${name}" "${regex}"
    COMMAND ${_size_cap} $<TARGET_FILE:rockshed> ${ARGN})
  set_tests_properties("cli: size bound ${name}" PROPERTIES TIMEOUT 30)
endfunction()
rockshed_size_refused("waveform samples from output_interval"
  "the waveform would have 5\\.0[0-9]*e\\+07 samples \\(output_interval = 1e-09 s over .* ms\\), more than the bound of 2e\\+06"
  impact ${BAD}/bound_output_interval.toml)
rockshed_size_refused("paper-scheme steps from duration"
  "bound_paper_duration\\.toml:[0-9]+: \\[solver\\] duration: the waveform would have 2e\\+08 samples"
  impact ${BAD}/bound_paper_duration.toml)
rockshed_size_refused("profile coordinates"
  "bound_profile\\.toml:6: \\[block\\] points: point 2: \\(1e\\+306, 1e\\+306\\) m is past the bound of a block's size, 100 m"
  impact ${BAD}/bound_profile.toml)
rockshed_size_refused("DEM discs from the box and d_min"
  "dem_bound_width\\.toml:[0-9]+: \\[dem\\.packing\\] width: .* needs up to 6\\.29686e\\+08 discs, more than the bound of 200000"
  dem pack ${BAD}/dem_bound_width.toml --no-cache)
# Decimal only: a leading zero is not octal (CLI11 alone reads -n 01000 as 512), hexadecimal
# is refused.
add_test(NAME "cli: numeric options with a leading zero are decimal, never octal"
         COMMAND rockshed uncertainty ${_num_unc} -n 01000 --seed 010 -j 01 -f json)
set_tests_properties("cli: numeric options with a leading zero are decimal, never octal" PROPERTIES
  PASS_REGULAR_EXPRESSION "\"samples\": 1000,[ \n]*\"seed\": 10,")
rockshed_number_refused("seed in hexadecimal" "--seed: must be a whole number from 0 to 9223372036854775807, got 0x10"
  uncertainty ${_num_unc} --seed 0x10)
rockshed_number_refused("snapshot-ms in hexadecimal" "--snapshot-ms: must be a finite number > 0 and <= 1e\\+06 ms, got 0x10"
  dem impact ${_num_dem} --snapshot-ms 0x10)
