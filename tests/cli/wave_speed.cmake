# CLI checks of `rockshed wave-speed` and `rockshed compare`, through the real binary.
# Included from tests/cli/CMakeLists.txt, after rockshed_expect_failure().
set(_table2 ${PROJECT_SOURCE_DIR}/data/seed_paper_table2.csv)
set(_out ${CMAKE_CURRENT_BINARY_DIR})

add_test(NAME "cli: wave-speed fit text with prediction interval"
         COMMAND $<TARGET_FILE:rockshed> wave-speed fit ${_table2} --material sand --predictor Dr --at 27.6)
set_tests_properties("cli: wave-speed fit text with prediction interval" PROPERTIES PASS_REGULAR_EXPRESSION
  "Vσ = 109\\.10 \\+ 1\\.6809 · Dr.*95 % prediction interval.*Dr is within the data range")

add_test(NAME "cli: wave-speed fit json keys"
         COMMAND $<TARGET_FILE:rockshed> wave-speed fit ${_table2} --material Gravel --predictor Dc --at 88 --format json)
set_tests_properties("cli: wave-speed fit json keys" PROPERTIES PASS_REGULAR_EXPRESSION
  "\"intercept_m_s\":.*\"slope_m_s_per_percent\":.*\"r2\":.*\"residual_se_m_s\":.*\"wave_speed_m_s\":.*\"prediction_low_m_s\":.*\"prediction_high_m_s\":")

add_test(NAME "cli: wave-speed fit csv"
         COMMAND $<TARGET_FILE:rockshed> wave-speed fit ${_table2} --material sand --predictor Dc --format csv)
set_tests_properties("cli: wave-speed fit csv" PROPERTIES PASS_REGULAR_EXPRESSION
  "^kind,specimen,material,predictor,predictor_percent,wave_speed_m_s,fitted_m_s,residual_m_s")

add_test(NAME "cli: wave-speed extrapolation allowed is flagged"
         COMMAND $<TARGET_FILE:rockshed> wave-speed fit ${_table2} --material sand --predictor Dr --at 90
                 --allow-extrapolation)
set_tests_properties("cli: wave-speed extrapolation allowed is flagged" PROPERTIES PASS_REGULAR_EXPRESSION
  "EXTRAPOLATED")

add_test(NAME "cli: wave-speed Dr-vs-Dc table"
         COMMAND $<TARGET_FILE:rockshed> wave-speed table ${_table2} --format markdown)
set_tests_properties("cli: wave-speed Dr-vs-Dc table" PROPERTIES PASS_REGULAR_EXPRESSION
  "\\| test \\| material \\| Dr \\[%\\] \\| Dc \\[%\\] \\| Vσ measured \\[m/s\\] \\| Vσmod paper \\[m/s\\] \\| fitted by Dr \\[m/s\\] \\| fitted by Dc \\[m/s\\]")

rockshed_expect_failure("cli: wave-speed extrapolation refused, no output file"
  "rockshed: error: --at: 90 % is outside the data range \\[2\\.7, 74\\] %.*--allow-extrapolation"
  COMMAND $<TARGET_FILE:rockshed> wave-speed fit ${_table2} --material sand --predictor Dr --at 90
          -o ${_out}/ws_extrapolated.txt
  FILES ${_out}/ws_extrapolated.txt)

rockshed_expect_failure("cli: wave-speed unknown material"
  "seed_paper_table2\\.csv: data: unknown material \"clay\"; the file has \"Sand\", \"Gravel\""
  COMMAND $<TARGET_FILE:rockshed> wave-speed fit ${_table2} --material clay --predictor Dr)

# CLI11 validators: the message is CLI11's own (two lines, with its --help hint).
add_test(NAME "cli: wave-speed bad predictor"
         COMMAND $<TARGET_FILE:rockshed> wave-speed fit ${_table2} --material sand --predictor e)
set_tests_properties("cli: wave-speed bad predictor" PROPERTIES WILL_FAIL TRUE)

rockshed_expect_failure("cli: wave-speed non-numeric cell names file, line and column"
  "bad_wave_speed\\.csv:4: column Dr_percent: expected a number, got \"dense\""
  COMMAND $<TARGET_FILE:rockshed> wave-speed fit ${CMAKE_CURRENT_SOURCE_DIR}/cases/bad_wave_speed.csv
          --material sand --predictor Dr)

rockshed_expect_failure("cli: wave-speed fewer than 3 points"
  "material \"gravel\", predictor Dr: a line needs at least 3 points"
  COMMAND $<TARGET_FILE:rockshed> wave-speed fit ${CMAKE_CURRENT_SOURCE_DIR}/cases/bad_wave_speed.csv
          --material gravel --predictor Dr)

# ---- rockshed compare ------------------------------------------------------------
add_test(NAME "example: compare compare_standard_2t_weight"
         COMMAND $<TARGET_FILE:rockshed> compare ${PROJECT_SOURCE_DIR}/examples/compare_standard_2t_weight.toml)
set_tests_properties("example: compare compare_standard_2t_weight" PROPERTIES PASS_REGULAR_EXPRESSION
  "peak force \\[kN\\].*seed paper model \\(3D axisymmetric\\) +force on the block +[0-9]+\\.[0-9] .*transmitted-force model \\(load on the slab\\) +load on the slab +[0-9]+\\.[0-9] .*Japan Road Association manual +force on the block +[0-9]+\\.[0-9] .* checked.*FEDRO/ASTRA guideline +force on the block +[0-9]+\\.[0-9] .* source not checked.*regression on Dc = 89\\.1 % of Sand")

add_test(NAME "cli: compare json list of methods"
         COMMAND $<TARGET_FILE:rockshed> compare ${PROJECT_SOURCE_DIR}/examples/compare_standard_2t_weight.toml --format json)
set_tests_properties("cli: compare json list of methods" PROPERTIES PASS_REGULAR_EXPRESSION
  "\"methods\": \\[.*\"method\": .*\"peak_force_N\": [0-9].*\"confidence\": \"source not checked\".*\"inputs\": \\[")

add_test(NAME "cli: compare 2D case is per metre and formulas need a 3D mass"
         COMMAND $<TARGET_FILE:rockshed> compare ${PROJECT_SOURCE_DIR}/examples/paper_5_2_type2.toml)
set_tests_properties("cli: compare 2D case is per metre and formulas need a 3D mass" PROPERTIES PASS_REGULAR_EXPRESSION
  "peak force \\[kN/m\\].*seed paper model \\(2D, per metre of depth\\) +force on the block +[0-9]+\\.[0-9] .*needs: m \\(\\[codes\\] block_mass.*not comparable number for number")

rockshed_expect_failure("cli: compare unknown [codes] key, no output file"
  "bad_codes\\.toml:16: \\[codes\\] lambda: unknown key"
  COMMAND $<TARGET_FILE:rockshed> compare ${CMAKE_CURRENT_SOURCE_DIR}/cases/bad_codes.toml
          -o ${_out}/compare_bad.txt
  FILES ${_out}/compare_bad.txt)

# ---- the load on the slab (docs/model.md) -------------------------------------------
add_test(NAME "cli: impact json has the load on the slab"
         COMMAND $<TARGET_FILE:rockshed> impact ${PROJECT_SOURCE_DIR}/examples/paper_5_2_type2.toml --format json)
set_tests_properties("cli: impact json has the load on the slab" PROPERTIES PASS_REGULAR_EXPRESSION
  "\"peak_transmitted_force_N\": [0-9.e+]+,.*\"transmitted_to_impact_ratio\": 1\\.[0-9]+,.*\"load_spread_half_width_m\": 0\\.[0-9]+,.*\"slab_load_status\": \"ok\"")
