# Case files through the real binary: every command reads the parts it needs from one
# parse, and the names of every table and key are checked against the case schema
# (docs/case-keys.md) whichever command reads the file. Included from
# tests/cli/CMakeLists.txt, after rockshed_expect_failure().
set(CASES_OUT ${CMAKE_CURRENT_BINARY_DIR}/case_files)
file(MAKE_DIRECTORY ${CASES_OUT})

# `dem pack` reads only the DEM cushion: it packs the cushion of every shipped DEM case,
# whatever other tables ([block], [dem.scene], [dem.calibration]) the file has.
file(GLOB _dem_examples ${EXAMPLES}/dem_*.toml)
foreach(_case IN LISTS _dem_examples)
  get_filename_component(_name ${_case} NAME_WLE)
  add_test(NAME "example: dem pack ${_name}"
           COMMAND rockshed dem pack ${_case} -q --format json
                   --cache-dir ${CMAKE_CURRENT_BINARY_DIR}/dem_runs_cache)
  set_tests_properties("example: dem pack ${_name}" PROPERTIES
    PASS_REGULAR_EXPRESSION "\"case\": \"[^\"]*${_name}\\.toml\",.*\"void_ratio_interior\": 0\\.[0-9]+,"
    RESOURCE_LOCK dem_runs_cache)
endforeach()

# Bad names, written here so that the line numbers are visible (lines 1-11: a valid model).
set(_model "[block]\nmass = 2000.0\ndimension = \"2d\"\nshape = \"flat\"\ndiameter = 1.0\n[impact]\nheight = 30.0\n[cushion]\ndensity = 2145.0\nwave_speed = 98.3\nthickness = 0.9\n")
file(WRITE ${CASES_OUT}/unknown_table.toml "${_model}[solvr]\nintegrator = \"paper\"\n")
file(WRITE ${CASES_OUT}/misspelt_required.toml "[block]\nmas = 2000.0\ndimension = \"2d\"\nshape = \"flat\"\ndiameter = 1.0\n")
file(WRITE ${CASES_OUT}/misplaced_key.toml "[dem]\nseed = 1\nd_min = 0.01\n")
file(WRITE ${CASES_OUT}/dem_scene_typo.toml "${_model}[dem]\nseed = 1\n[dem.scene]\nsurface_disc_diamter = 0.05\n")
file(WRITE ${CASES_OUT}/unused_key.toml "${_model}[uncertainty]\nsamples = 1000\n[uncertainty.mass]\ndistribution = \"normal\"\nstd = 100.0\nlow = 1500.0\n")

rockshed_expect_failure("cli: an unknown table is named with its line and the table meant"
  "unknown_table\\.toml:12: \\[solvr\\]: unknown table; did you mean \\[solver\\]\\?"
  COMMAND $<TARGET_FILE:rockshed> impact ${CASES_OUT}/unknown_table.toml -o ${CASES_OUT}/unknown_table.txt
  FILES ${CASES_OUT}/unknown_table.txt)

rockshed_expect_failure("cli: a misspelt required key is an unknown key naming the required one"
  "misspelt_required\\.toml:2: \\[block\\] mas: unknown key; did you mean \"mass\"\\? \\(\"mass\" is required and missing\\)"
  COMMAND $<TARGET_FILE:rockshed> compare ${CASES_OUT}/misspelt_required.toml)

rockshed_expect_failure("cli: a misplaced key names the table it belongs to"
  "misplaced_key\\.toml:3: \\[dem\\] d_min: unknown key; it is a key of \\[dem\\.particles\\], \\[dem\\.scene3d\\] \\(known keys here: time_step, seed, cache, cache_dir, overlap_warning_ratio\\)"
  COMMAND $<TARGET_FILE:rockshed> dem pack ${CASES_OUT}/misplaced_key.toml -q --no-cache)

# The whole file is checked, also the tables the command does not read.
rockshed_expect_failure("cli: impact refuses a typo in [dem.scene]"
  "dem_scene_typo\\.toml:15: \\[dem\\.scene\\] surface_disc_diamter: unknown key; did you mean \"surface_disc_diameter\"\\?"
  COMMAND $<TARGET_FILE:rockshed> impact ${CASES_OUT}/dem_scene_typo.toml)

rockshed_expect_failure("cli: a key the settings do not read says why"
  "unused_key\\.toml:17: \\[uncertainty\\.mass\\] low: does not apply with distribution = \"normal\""
  COMMAND $<TARGET_FILE:rockshed> uncertainty ${CASES_OUT}/unused_key.toml -o ${CASES_OUT}/unused_key.txt
  FILES ${CASES_OUT}/unused_key.txt)
