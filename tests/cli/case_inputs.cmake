# What an engineer writes in a case file, through the real binary: quantities with units,
# plausibility warnings in every format, Vσ from the cushion's measured densities, and the
# CLI's messages for misspelt keys and paths. Included from
# tests/cli/CMakeLists.txt, after rockshed_expect_failure().
set(INPUTS_OUT ${CMAKE_CURRENT_BINARY_DIR}/case_inputs)
file(MAKE_DIRECTORY ${INPUTS_OUT})
set(_data ${PROJECT_SOURCE_DIR}/data/seed_paper_table2.csv)

# The README's worked example gives, with units and Dc derived from the densities, the same
# results to the last digit as its twin written in SI with Dc = 100·1600/1800 given.
file(WRITE ${INPUTS_OUT}/boulder_si.toml
  "[block]\nmass = 5000\ndimension = \"3d\"\nshape = \"hemisphere\"\ndiameter = 1.5\n"
  "[impact]\nheight = 30\n[cushion]\ndensity = 1600\nthickness = 1.2\nmaterial = \"sand\"\n"
  "wave_speed = { data = \"${_data}\", material = \"sand\", predictor = \"Dc\", value = 88.88888888888889 }\n"
  "[codes]\nlame_constant = 1e6\nfriction_angle = 35\nunit_weight = 16000\n")
add_test(NAME "example: boulder_5t_sand_dry_density equals its SI twin"
  COMMAND ${CMAKE_COMMAND}
    "-DCMD1=$<TARGET_FILE:rockshed>;impact;${EXAMPLES}/boulder_5t_sand_dry_density.toml;-f;json"
    "-DCMD2=$<TARGET_FILE:rockshed>;impact;${INPUTS_OUT}/boulder_si.toml;-f;json"
    "-DKEYS=mass_kg;impact_velocity_m_s;density_kg_m3;thickness_m;wave_speed_m_s;wave_speed_predictor_value_percent;peak_force_N;max_penetration_m;first_wave_duration_s"
    "-DEXPECT=\"degree_of_compaction_percent\": 88\\.8888[0-9]*,.*\"wave_speed_predictor_origin\": \"max_dry_density\".*\"given_with_units\": \\[.*\"given\": \"\\\\\"5 t\\\\\"\""
    -P ${CMAKE_CURRENT_SOURCE_DIR}/same_json_values.cmake)
add_test(NAME "example: boulder_5t_sand_dry_density compare evaluates the formulas from unit strings"
  COMMAND ${CMAKE_COMMAND}
    "-DCMD1=$<TARGET_FILE:rockshed>;compare;${EXAMPLES}/boulder_5t_sand_dry_density.toml;-f;json"
    "-DCMD2=$<TARGET_FILE:rockshed>;compare;${INPUTS_OUT}/boulder_si.toml;-f;json"
    "-DKEYS=peak_force_N"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/same_json_values.cmake)
add_test(NAME "example: boulder_5t_sand_dry_density text echoes the units and Dc"
         COMMAND rockshed impact ${EXAMPLES}/boulder_5t_sand_dry_density.toml)
set_tests_properties("example: boulder_5t_sand_dry_density text echoes the units and Dc" PROPERTIES
  PASS_REGULAR_EXPRESSION "Dc = ρ/ρ_max = 88\\.9 % with ρ_max = 1800 kg/m³.*\\[block\\] mass +\"5 t\" +5000 +kg.*\\[codes\\] lame_constant +\"1000 kN/m2\" +1e\\+06 +Pa")

# A unit of another quantity: one line naming file, line, key, the unit and those accepted.
file(WRITE ${INPUTS_OUT}/mass_in_m.toml
  "[block]\nmass = \"2 m\"\ndimension = \"3d\"\nshape = \"hemisphere\"\ndiameter = 1.5\n"
  "[impact]\nheight = 30\n[cushion]\ndensity = 1600\nthickness = 1.2\nwave_speed = 150\n")
rockshed_expect_failure("cli: a unit of another quantity names the key, the unit and the units accepted"
  "mass_in_m\\.toml:2: \\[block\\] mass: \"2 m\": m is not a unit of mass \\(accepted: kg, t, g\\); m is a unit of length"
  COMMAND $<TARGET_FILE:rockshed> impact ${INPUTS_OUT}/mass_in_m.toml -o ${INPUTS_OUT}/mass_in_m.txt
  FILES ${INPUTS_OUT}/mass_in_m.txt)

# The common unit slips in SI numbers: warnings with the likely slip in every format, and in
# every batch row; the exit status stays 0.
file(WRITE ${INPUTS_OUT}/slips.toml
  "[block]\nmass = 5\ndimension = \"3d\"\nshape = \"hemisphere\"\ndiameter = 1.5\n"
  "[impact]\nheight = 30\n[cushion]\ndensity = 1600\nthickness = 1.2\nwave_speed = 150\n"
  "[codes]\nlame_constant = 1000\nfriction_angle = 0.61\n")
set(_slip "\\[block\\] mass 5 kg is unusually small for a rockfall block \\(did you mean \\\\?\"5 t\\\\?\"\\?\\)")
foreach(cmd "impact" "compare")
  foreach(fmt text markdown json)
    add_test(NAME "cli: ${cmd} -f ${fmt} shows the plausibility warnings"
             COMMAND rockshed ${cmd} ${INPUTS_OUT}/slips.toml -f ${fmt})
    set_tests_properties("cli: ${cmd} -f ${fmt} shows the plausibility warnings" PROPERTIES
      PASS_REGULAR_EXPRESSION "${_slip}.*did you mean \\\\?\"1000 kN/m2\\\\?\".*radians\\? \\\\?\"0\\.61 rad\\\\?\" is 34\\.95 deg")
  endforeach()
endforeach()
# CSV: the warnings' text in the row (quotes doubled), the three slips in it.
foreach(cmd "impact" "compare")
  add_test(NAME "cli: ${cmd} -f csv carries the plausibility warnings' text"
           COMMAND rockshed ${cmd} ${INPUTS_OUT}/slips.toml -f csv)
  set_tests_properties("cli: ${cmd} -f csv carries the plausibility warnings' text" PROPERTIES
    PASS_REGULAR_EXPRESSION "warnings.*\n.*mass 5 kg is unusually small.*1000 kN/m2.*0\\.61 rad")
endforeach()
add_test(NAME "cli: batch rows carry the case's plausibility warnings"
         COMMAND rockshed batch ${INPUTS_OUT}/slips.toml -f json)
set_tests_properties("cli: batch rows carry the case's plausibility warnings" PROPERTIES
  PASS_REGULAR_EXPRESSION "\"warnings\": \\[[^]]*${_slip}")
add_test(NAME "cli: report HTML shows the plausibility warnings"
         COMMAND sh -c "$<TARGET_FILE:rockshed> report ${INPUTS_OUT}/slips.toml -o ${INPUTS_OUT}/slips.html && grep -o 'unusually small for a rockfall block (did you mean &quot;5 t&quot;?)' ${INPUTS_OUT}/slips.html")
set_tests_properties("cli: report HTML shows the plausibility warnings" PROPERTIES
  PASS_REGULAR_EXPRESSION "did you mean")

# A weak regression (gravel on Dc: R² ≈ 0.01) is used with a warning that says what it
# means for Vσ's interval.
file(WRITE ${INPUTS_OUT}/gravel_dc.toml
  "[block]\nmass = \"10 t\"\ndimension = \"3d\"\nshape = \"hemisphere\"\ndiameter = 1.9\n"
  "[impact]\nheight = 20\n[cushion]\ndensity = \"1.9 t/m3\"\nmax_dry_density = \"2.15 t/m3\"\nthickness = 1.0\nmaterial = \"gravel\"\n"
  "wave_speed = { data = \"${_data}\", material = \"gravel\", predictor = \"Dc\" }\n")
add_test(NAME "cli: a weak Vsigma regression is warned with its interval"
         COMMAND rockshed impact ${INPUTS_OUT}/gravel_dc.toml)
set_tests_properties("cli: a weak Vsigma regression is warned with its interval" PROPERTIES
  PASS_REGULAR_EXPRESSION "! the Vσ regression of Gravel on Dc [^\n]* is weak: R² = 0\\.[0-4][0-9]:[^\n]*95 % prediction interval \\[[0-9.]+, [0-9.]+\\] m/s[^\n]*check the design at both ends")

# A relative data path that does not resolve: the case line, and relative to what.
file(MAKE_DIRECTORY ${INPUTS_OUT}/sub)
file(WRITE ${INPUTS_OUT}/sub/bad_path.toml
  "[block]\nmass = 5000\ndimension = \"3d\"\nshape = \"hemisphere\"\ndiameter = 1.5\n"
  "[impact]\nheight = 30\n[cushion]\ndensity = 1600\nthickness = 1.2\n"
  "wave_speed = { data = \"../data/seed_paper_table2.csv\", material = \"sand\", predictor = \"Dc\", value = 89 }\n")
rockshed_expect_failure("cli: a relative data path that does not resolve names the case line and the folder"
  "bad_path\\.toml:11: \\[cushion\\.wave_speed\\] data: no such data file \"\\.\\./data/seed_paper_table2\\.csv\" \\(a relative path is relative to the case file's folder: [^)]*case_inputs/data/seed_paper_table2\\.csv\\)"
  COMMAND $<TARGET_FILE:rockshed> impact ${INPUTS_OUT}/sub/bad_path.toml)

# A misspelt required table: did you mean, at its line.
file(WRITE ${INPUTS_OUT}/misspelt_table.toml
  "[block]\nmass = 5000\ndimension = \"3d\"\nshape = \"hemisphere\"\ndiameter = 1.5\n"
  "[impact]\nheight = 30\n[cushon]\ndensity = 1600\n")
rockshed_expect_failure("cli: a misspelt required table: did you mean"
  "misspelt_table\\.toml:8: \\[cushon\\]: unknown table; did you mean \\[cushion\\]\\?"
  COMMAND $<TARGET_FILE:rockshed> compare ${INPUTS_OUT}/misspelt_table.toml)

# -f,--format and -o,--output on every command.
foreach(sub "list" "dem;bench" "report")
  string(REPLACE ";" " " name "${sub}")
  add_test(NAME "cli: ${name} has -f,--format" COMMAND rockshed ${sub} --help)
  set_tests_properties("cli: ${name} has -f,--format" PROPERTIES PASS_REGULAR_EXPRESSION "-f,--format TEXT")
endforeach()
foreach(sub "impact" "compare" "report" "list" "wave-speed;fit" "wave-speed;table" "dem;pack" "dem;bench"
            "dem;impact" "dem;calibrate" "check" "batch" "uncertainty" "bench")
  string(REPLACE ";" " " name "${sub}")
  add_test(NAME "cli: ${name} has -o,--output" COMMAND rockshed ${sub} --help)
  set_tests_properties("cli: ${name} has -o,--output" PROPERTIES PASS_REGULAR_EXPRESSION "-o,--output TEXT")
endforeach()
add_test(NAME "cli: list -f json -o writes the shapes from the table"
         COMMAND sh -c "$<TARGET_FILE:rockshed> list shapes -f json -o ${INPUTS_OUT}/shapes.json && cat ${INPUTS_OUT}/shapes.json")
set_tests_properties("cli: list -f json -o writes the shapes from the table" PROPERTIES
  PASS_REGULAR_EXPRESSION "\"shapes\": \\[.*\"keyword\": \"hemisphere\"")

# The README prints the worked example's report as the binary prints it.
add_test(NAME "example: the README shows the output of the boulder_5t_sand_dry_density example"
  COMMAND ${CMAKE_COMMAND} -DROCKSHED=$<TARGET_FILE:rockshed> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          "-DARGS=impact;examples/boulder_5t_sand_dry_density.toml"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/readme_example.cmake)

# The Monte Carlo's report shows the case's input warnings too, and runs on a Dc derived
# from the densities.
file(READ ${INPUTS_OUT}/slips.toml _slips)
file(WRITE ${INPUTS_OUT}/slips_uncertainty.toml "${_slips}[uncertainty]\nsamples = 1000\n[uncertainty.mass]\ndistribution = \"uniform\"\nlow = \"4 kg\"\nhigh = \"6 kg\"\n")
add_test(NAME "cli: uncertainty shows the plausibility warnings"
         COMMAND rockshed uncertainty ${INPUTS_OUT}/slips_uncertainty.toml -f json)
set_tests_properties("cli: uncertainty shows the plausibility warnings" PROPERTIES
  PASS_REGULAR_EXPRESSION "\"warnings\": \\[[^]]*${_slip}")
file(READ ${EXAMPLES}/boulder_5t_sand_dry_density.toml _boulder)
string(REPLACE "../data/" "${PROJECT_SOURCE_DIR}/data/" _boulder "${_boulder}")
file(WRITE ${INPUTS_OUT}/boulder_uncertainty.toml "${_boulder}[uncertainty]\nsamples = 1000\n[uncertainty.wave_speed]\ndistribution = \"regression\"\n")
add_test(NAME "cli: uncertainty of the regression at a Dc derived from the densities"
         COMMAND rockshed uncertainty ${INPUTS_OUT}/boulder_uncertainty.toml)
set_tests_properties("cli: uncertainty of the regression at a Dc derived from the densities" PROPERTIES
  PASS_REGULAR_EXPRESSION "Dc = 88\\.8889 %")

# A site's own drop-test table with the columns of data/seed_paper_table2.csv works as
# `data`, relative to the case file's folder; four points are warned as too few.
file(WRITE ${INPUTS_OUT}/site_drop_tests.csv
  "specimen,material,Dc_percent,Dr_percent,wave_speed_m_s\n"
  "T1,site sand,86.0,30,121\nT2,site sand,89.0,42,150\nT3,site sand,92.0,55,181\nT4,site sand,95.0,66,208\n")
file(WRITE ${INPUTS_OUT}/site_table.toml
  "[block]\nmass = \"5 t\"\ndimension = \"3d\"\nshape = \"hemisphere\"\ndiameter = 1.5\n"
  "[impact]\nheight = 30\n[cushion]\ndensity = 1600\nmax_dry_density = 1780\nthickness = 1.2\nmaterial = \"sand\"\n"
  "wave_speed = { data = \"site_drop_tests.csv\", material = \"site sand\", predictor = \"Dc\" }\n")
add_test(NAME "cli: a site's own drop-test table works as data, few points warned"
         COMMAND rockshed impact ${INPUTS_OUT}/site_table.toml)
set_tests_properties("cli: a site's own drop-test table works as data, few points warned" PROPERTIES
  PASS_REGULAR_EXPRESSION "site sand regression on Dc = 89\\.9 %.*site_drop_tests\\.csv.*! the Vσ regression of site sand on Dc [^\n]* is weak: only 4 points \\(Student t with 2 degrees of freedom\\)")
