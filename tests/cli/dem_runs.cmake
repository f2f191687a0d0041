# rockshed dem impact | dem calibrate | check through the binary, on a small scene
# (1.0 m x 0.2 m cushion, packed once into the build tree's cache).
set(DEMC ${CMAKE_CURRENT_SOURCE_DIR}/cases)
set(DEM_CACHE ${CMAKE_CURRENT_BINARY_DIR}/dem_runs_cache)

add_test(NAME "cli: dem impact JSON summary keys"
         COMMAND rockshed dem impact ${DEMC}/dem_small.toml -q -f json --cache-dir ${DEM_CACHE})
set_tests_properties("cli: dem impact JSON summary keys" PROPERTIES
  PASS_REGULAR_EXPRESSION "\"peak_impact_force_N\": [0-9.e+]+,.*\"peak_transmitted_force_N\": [0-9.e+]+,.*\"max_penetration_m\": [0-9.e+-]+,.*\"rebound_velocity_m_s\": [0-9.e+-]+,.*\"wave_speed_arrival_m_s\": [0-9.e+]+,.*\"runtime_s\": [0-9.e+-]+"
  RESOURCE_LOCK dem_runs_cache)

add_test(NAME "cli: dem impact text says where the peaks come from and what was chosen"
         COMMAND rockshed dem impact ${DEMC}/dem_small.toml -q --cache-dir ${DEM_CACHE})
set_tests_properties("cli: dem impact text says where the peaks come from and what was chosen" PROPERTIES
  PASS_REGULAR_EXPRESSION "D / d_max = 7\\.5 \\(required >= 5.*peaks are taken from the 1 ms moving average of the 0\\.5 ms interval means"
  RESOURCE_LOCK dem_runs_cache)

# The labels name the case's own output interval, moving-average window and arrival
# threshold (dem_small_settings.toml: 1 ms, 4 ms, 2.5 kN/m), never the paper's defaults.
add_test(NAME "cli: dem impact labels follow the case's output settings"
         COMMAND rockshed dem impact ${DEMC}/dem_small_settings.toml -q --cache-dir ${DEM_CACHE})
set_tests_properties("cli: dem impact labels follow the case's output settings" PROPERTIES
  PASS_REGULAR_EXPRESSION "peak impact force F_f \\(4 ms moving average\\).*F_t = static \\+ 2\\.5 kN/m.*outputs every 1 ms \\(means over the interval\\), peaks from the 4 ms moving average.*peaks are taken from the 4 ms moving average of the 1 ms interval means"
  FAIL_REGULAR_EXPRESSION "1 ms moving average|0\\.5 ms|static \\+ 1 kN/m"
  RESOURCE_LOCK dem_runs_cache)
add_test(NAME "cli: check labels follow the case's output settings"
         COMMAND rockshed check ${DEMC}/dem_small_settings.toml -q --cache-dir ${DEM_CACHE} -f markdown)
set_tests_properties("cli: check labels follow the case's output settings" PROPERTIES
  PASS_REGULAR_EXPRESSION "DEM: peak impact force \\(4 ms moving average\\) \\(mean over seeds\\).*on the DEM's 1 ms samples.*peaks: the DEM's from the 4 ms moving average of the 1 ms interval means"
  FAIL_REGULAR_EXPRESSION "1 ms moving average|0\\.5 ms|1 kN/m over static|design\\.md"
  RESOURCE_LOCK dem_runs_cache)

add_test(NAME "cli: dem impact --out writes the waveform CSV and VTK snapshots"
         COMMAND sh -c "rm -rf out_small && $<TARGET_FILE:rockshed> dem impact ${DEMC}/dem_small.toml -q --cache-dir ${DEM_CACHE} --out out_small --snapshot-ms 5 >/dev/null && head -1 out_small/waveform.csv && ls out_small | grep -c vtu && grep -c '<VTKFile' out_small/snapshot_0005.00ms.vtu"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties("cli: dem impact --out writes the waveform CSV and VTK snapshots" PROPERTIES
  PASS_REGULAR_EXPRESSION "^t_s,impact_force_N,impact_force_avg_N,transmitted_force_N,.*\n[1-9][0-9]*\n1\n$"
  RESOURCE_LOCK dem_runs_cache)

# The base force along x (docs/dem.md "Base force and its spread"): the summary keys, the
# line pressure p(x, t) at the chosen times (10 bins of 0.1 m on the 1 m box), the
# default times in --out (the first at t = 0, the sample at 0.5 ms), and refused times
# that write nothing.
add_test(NAME "cli: dem impact JSON has the second wave and the load spread"
         COMMAND rockshed dem impact ${DEMC}/dem_small.toml -q -f json --cache-dir ${DEM_CACHE})
set_tests_properties("cli: dem impact JSON has the second wave and the load spread" PROPERTIES
  PASS_REGULAR_EXPRESSION "\"second_wave_found\": (true|false),.*\"impact_point_x_m\": 0\.5[0-9]*,.*\"load_spread_half_width_50_m\": [0-9.e+-]+,.*\"load_spread_half_width_m\": [0-9.e+-]+,.*\"peak_line_pressure_Pa\": [1-9][0-9.e+]*,.*\"peak_line_pressure_dynamic_Pa\": [1-9][0-9.e+]*,.*\"base_profile_bin_width_m\": 0\.1,"
  RESOURCE_LOCK dem_runs_cache)
add_test(NAME "cli: dem impact --base-profile writes p(x, t) at the chosen times"
         COMMAND sh -c "rm -f bp_small.csv && $<TARGET_FILE:rockshed> dem impact ${DEMC}/dem_small.toml -q --cache-dir ${DEM_CACHE} --base-profile bp_small.csv --base-profile-ms 2,4 >/dev/null && head -2 bp_small.csv && wc -l < bp_small.csv"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties("cli: dem impact --base-profile writes p(x, t) at the chosen times" PROPERTIES
  PASS_REGULAR_EXPRESSION "^t_s,x_m,p_Pa,p_dynamic_Pa\n0\\.002[0-9]*,0\\.05,[0-9.e+-]+,[0-9.e+-]+\n *21\n$"
  RESOURCE_LOCK dem_runs_cache)
add_test(NAME "cli: dem impact --out writes base_profile.csv at the default times"
         COMMAND sh -c "rm -rf out_bp && $<TARGET_FILE:rockshed> dem impact ${DEMC}/dem_small.toml -q --cache-dir ${DEM_CACHE} --out out_bp >/dev/null && head -2 out_bp/base_profile.csv"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties("cli: dem impact --out writes base_profile.csv at the default times" PROPERTIES
  PASS_REGULAR_EXPRESSION "^t_s,x_m,p_Pa,p_dynamic_Pa\n0\\.0005[0-9]*,0\\.05,"
  RESOURCE_LOCK dem_runs_cache)
rockshed_expect_failure("cli: dem impact --base-profile-ms refuses NaN with the range"
  "--base-profile-ms: must be a finite number >= 0 and <= 1e\\+06 ms from the first contact, got nan"
  COMMAND $<TARGET_FILE:rockshed> dem impact ${DEMC}/dem_small.toml -q --cache-dir ${DEM_CACHE} --base-profile ${CMAKE_CURRENT_BINARY_DIR}/bp_nan.csv --base-profile-ms 2,nan
  FILES ${CMAKE_CURRENT_BINARY_DIR}/bp_nan.csv)
rockshed_expect_failure("cli: dem impact --base-profile-ms refuses a negative time"
  "--base-profile-ms: -1 is out of range: >= 0 and <= 1e\\+06 ms from the first contact"
  COMMAND $<TARGET_FILE:rockshed> dem impact ${DEMC}/dem_small.toml -q --cache-dir ${DEM_CACHE} --base-profile ${CMAKE_CURRENT_BINARY_DIR}/bp_negative.csv --base-profile-ms -1
  FILES ${CMAKE_CURRENT_BINARY_DIR}/bp_negative.csv)
rockshed_expect_failure("cli: dem impact --base-profile-ms after the run writes nothing"
  "--base-profile-ms: base profile time 500 ms is outside the run: times from the first contact in \\[0, [0-9.]+\\] ms"
  COMMAND $<TARGET_FILE:rockshed> dem impact ${DEMC}/dem_small.toml -q --cache-dir ${DEM_CACHE} --base-profile ${CMAKE_CURRENT_BINARY_DIR}/bp_late.csv --base-profile-ms 500 --out ${CMAKE_CURRENT_BINARY_DIR}/out_late
  FILES ${CMAKE_CURRENT_BINARY_DIR}/bp_late.csv ${CMAKE_CURRENT_BINARY_DIR}/out_late/waveform.csv ${CMAKE_CURRENT_BINARY_DIR}/out_late/base_profile.csv ${CMAKE_CURRENT_BINARY_DIR}/out_late/summary.txt)
set_tests_properties("cli: dem impact --base-profile-ms after the run writes nothing" PROPERTIES
  RESOURCE_LOCK dem_runs_cache)
rockshed_expect_failure("cli: dem impact --base-profile-ms needs a file to write"
  "--base-profile-ms: needs --base-profile FILE or --out DIR"
  COMMAND $<TARGET_FILE:rockshed> dem impact ${DEMC}/dem_small.toml -q --cache-dir ${DEM_CACHE} --base-profile-ms 2)

# On the small case's 0.2 m cushion the reflected wave is back (2T/c - w/2, about 1 ms)
# before the punch is engaged: no loading definition, and the report says why per run.
add_test(NAME "cli: dem calibrate over seeds: each definition, the recommendation, the seeds"
         COMMAND rockshed dem calibrate ${DEMC}/dem_small.toml -q -f json --cache-dir ${DEM_CACHE} -j 2)
set_tests_properties("cli: dem calibrate over seeds: each definition, the recommendation, the seeds" PROPERTIES
  PASS_REGULAR_EXPRESSION "\"wave_speed_arrival_m_s\": [1-9][0-9.e+]*,\n  \"wave_speed_arrival_sd_m_s\": [0-9.e+-]+,.*\"wave_speed_waveform_m_s\": [1-9][0-9.e+]*,\n  \"wave_speed_waveform_sd_m_s\": [0-9.e+-]+,.*\"wave_speed_recommended_m_s\": [1-9][0-9.e+]*,\n  \"wave_speed_recommended_definition\": \"(arrival|waveform)\",\n  \"free_fall_peak_impact_force_N\": [1-9][0-9.e+]*,\n  \"free_fall_peak_impact_force_sd_N\": [0-9.e+-]+,.*\"seeds\": \\[\n    {\n      \"seed\": 5,.*\"seed\": 6,.*\"seed\": 7,.*seed 5, v = 15 m/s: no loading wave speed: not even the rising part"
  RESOURCE_LOCK dem_runs_cache)

add_test(NAME "cli: dem calibrate --emit-toml writes the wave_speed line with its provenance"
         COMMAND sh -c "rm -f emitted.toml && $<TARGET_FILE:rockshed> dem calibrate ${DEMC}/dem_small.toml -q --seeds 2 --cache-dir ${DEM_CACHE} --emit-toml emitted.toml -o calibrate.txt && cat emitted.toml"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties("cli: dem calibrate --emit-toml writes the wave_speed line with its provenance" PROPERTIES
  PASS_REGULAR_EXPRESSION "^\\[cushion\\]\nwave_speed = [1-9][0-9]*\\.[0-9]  # m/s, DEM calibration \\((arrival|waveform) definition, seeds 5–6, 95 % interval -?[0-9.]+–[0-9.]+ m/s\\), rockshed [0-9.]+, .*dem_small\\.toml\n\n\\[cushion\\.dem_calibration\\]  # the calibration's cushion and block\ndensity = [0-9.]+  # kg/m³\ndiameter = [0-9.]+  # m\nthickness = [0-9.]+  # m\ndimension = \"2d\"\n$"
  RESOURCE_LOCK dem_runs_cache)

add_test(NAME "cli: check runs the model beside the DEM and names the recommended Vsigma"
         COMMAND rockshed check ${DEMC}/dem_small.toml -q --cache-dir ${DEM_CACHE} --seeds 2)
set_tests_properties("cli: check runs the model beside the DEM and names the recommended Vsigma" PROPERTIES
  PASS_REGULAR_EXPRESSION "first-wave L2 error.*recommended Vsigma = [0-9.]+ m/s \\((arrival|waveform) definition\\): with it the model reproduces the DEM's free fall best"
  RESOURCE_LOCK dem_runs_cache)

add_test(NAME "cli: check --against predicts another case with the recommended Vsigma"
         COMMAND rockshed check ${DEMC}/dem_small.toml -q --cache-dir ${DEM_CACHE} --seeds 1 -f json --against ${DEMC}/dem_small_loading.toml)
set_tests_properties("cli: check --against predicts another case with the recommended Vsigma" PROPERTIES
  PASS_REGULAR_EXPRESSION "\"cross_validation\": \\[\n    {\n      \"scene\": \"[^\"]*dem_small_loading\\.toml\",\n      \"dem_peak_impact_force_N\": [1-9]"
  RESOURCE_LOCK dem_runs_cache)


rockshed_expect_failure("cli: dem impact refuses a block wider than the box"
  "dem_too_wide\\.toml:21: \\[dem\\.packing\\] width: the block \\(D = 1\\.2 m\\) is wider than the box W = 1 m minus two particles"
  COMMAND $<TARGET_FILE:rockshed> dem impact ${DEMC}/dem_too_wide.toml -q --cache-dir ${DEM_CACHE} --out ${CMAKE_CURRENT_BINARY_DIR}/out_wide
  FILES ${CMAKE_CURRENT_BINARY_DIR}/out_wide/waveform.csv)
rockshed_expect_failure("cli: dem impact refuses a cushion thinner than 3 particles"
  "dem_too_thin\\.toml:15: \\[cushion\\] thickness: the cushion T = 0\\.1 m is thinner than 3 particles \\(3 d_max = 0\\.12 m\\)"
  COMMAND $<TARGET_FILE:rockshed> dem impact ${DEMC}/dem_too_thin.toml -q --cache-dir ${DEM_CACHE})
rockshed_expect_failure("cli: dem impact refuses a negative mass"
  "dem_negative_mass\\.toml:4: \\[block\\] mass: must be > 0 kg \\(got -150\\)"
  COMMAND $<TARGET_FILE:rockshed> dem impact ${DEMC}/dem_negative_mass.toml -q --cache-dir ${DEM_CACHE})
rockshed_expect_failure("cli: dem impact names a bad [dem.scene] value with its line"
  "dem_bad_mode\\.toml:26: \\[dem\\.scene\\] mode: unknown value \"freefall\""
  COMMAND $<TARGET_FILE:rockshed> dem impact ${DEMC}/dem_bad_mode.toml -q --cache-dir ${DEM_CACHE})

# The DEM examples: the analytical model reads them as any case; one runs through the
# DEM on the paper's full cushion (packed once into the build tree's cache, ~10 s).
foreach(name dem_paper_5_2_type1 dem_paper_5_2_type2 dem_paper_5_2_type3 dem_paper_4_type2
             dem_paper_3_flat_D0.5 dem_paper_3_flat_D1.0 dem_paper_3_flat_D1.5 dem_paper_3_flat_D2.0)
  add_test(NAME "example: impact ${name}" COMMAND rockshed impact ${EXAMPLES}/${name}.toml --format json)
  set_tests_properties("example: impact ${name}" PROPERTIES PASS_REGULAR_EXPRESSION "\"first_wave_complete\": true")
endforeach()
add_test(NAME "example: dem impact dem_paper_5_2_type2 (paper scene, 2000 kg/m at 28 m/s)"
         COMMAND rockshed dem impact ${EXAMPLES}/dem_paper_5_2_type2.toml -q -f json --cache-dir ${DEM_CACHE})
set_tests_properties("example: dem impact dem_paper_5_2_type2 (paper scene, 2000 kg/m at 28 m/s)" PROPERTIES
  PASS_REGULAR_EXPRESSION "\"peak_impact_force_N\": [0-9.e+]+.*\"end_reason\": \"the block left the cushion\""
  RESOURCE_LOCK dem_runs_cache)

add_test(NAME "cli: dem impact at constant velocity says why it has no loading window"
         COMMAND rockshed dem impact ${DEMC}/dem_small_loading.toml -q -f json --cache-dir ${DEM_CACHE})
set_tests_properties("cli: dem impact at constant velocity says why it has no loading window" PROPERTIES
  PASS_REGULAR_EXPRESSION "\"velocity_m_s\": 20,.*\"wave_speed_arrival_m_s\": [1-9][0-9.e+]*,.*\"loading_return_time_s\": [0-9.e+-]+,.*\"mode\": \"constant_velocity\",.*\"loading_plateau\": false,.*no loading wave speed: not even the rising part \\(S >= 2 d_max\\) is reached before the wave reflected from the base is back at t = 2T/c - w/2 = [0-9.]+ ms \\(c = T/t_p = [0-9.]+ m/s\\)"
  RESOURCE_LOCK dem_runs_cache)

# Physics guards (docs/dem.md "Physics guards"): grains through a soft base stop the
# packing with the likely cause; nothing is cached or written.
rockshed_expect_failure("cli: dem pack with grains through the base is refused, nothing cached"
  "packing \\(deposit\\): .* likely causes: normal_stiffness k_n = 0\\.001 N/m too low"
  COMMAND $<TARGET_FILE:rockshed> dem pack ${DEMC}/dem_soft_base.toml -q
          --cache-dir ${CMAKE_CURRENT_BINARY_DIR}/guard_cache --save ${CMAKE_CURRENT_BINARY_DIR}/guard_packing.txt
  FILES ${CMAKE_CURRENT_BINARY_DIR}/guard_cache ${CMAKE_CURRENT_BINARY_DIR}/guard_packing.txt)
