# Every example runs as a test through the real binary; error paths check the
# one-line message and that no output file is left behind.
set(EXAMPLES ${PROJECT_SOURCE_DIR}/examples)
set(BAD ${CMAKE_CURRENT_SOURCE_DIR}/cases)

foreach(name paper_5_2_type1 paper_5_2_type2 paper_5_2_type3 paper_5_2_type2_paper_scheme
             paper_3_flat_D0.5 paper_3_flat_D1.0 paper_3_flat_D1.5 paper_3_flat_D2.0
             standard_2t_weight_3d)
  add_test(NAME "example: impact ${name}"
           COMMAND rockshed impact ${EXAMPLES}/${name}.toml --format json)
  set_tests_properties("example: impact ${name}" PROPERTIES
    PASS_REGULAR_EXPRESSION "\"first_wave_complete\": true")
endforeach()

add_test(NAME "cli: impact text report in kN"
         COMMAND rockshed impact ${EXAMPLES}/paper_5_2_type2.toml)
set_tests_properties("cli: impact text report in kN" PROPERTIES
  PASS_REGULAR_EXPRESSION "peak impact force +3707\\.[0-9] kN/m")

add_test(NAME "cli: impact waveform file"
         COMMAND sh -c "$<TARGET_FILE:rockshed> impact ${EXAMPLES}/paper_5_2_type1.toml --format csv --waveform wave.csv >/dev/null && head -1 wave.csv"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties("cli: impact waveform file" PROPERTIES
  PASS_REGULAR_EXPRESSION "^t_s,penetration_m,velocity_m_s,stress_Pa,contact_area_m2,projected_area_m2,contact_angle_deg,force_N")

add_test(NAME "cli: list shapes"
         COMMAND rockshed list shapes)
set_tests_properties("cli: list shapes" PROPERTIES PASS_REGULAR_EXPRESSION "cap +cylinder with a spherical-cap bottom")

function(rockshed_expect_failure name regex)
  cmake_parse_arguments(ARG "" "RC" "COMMAND;FILES;UNCHANGED" ${ARGN})
  add_test(NAME "${name}"
           COMMAND ${CMAKE_COMMAND} "-DCMD=${ARG_COMMAND}" "-DEXPECT_STDERR=${regex}"
                   "-DMUST_NOT_EXIST=${ARG_FILES}" "-DEXPECT_RC=${ARG_RC}"
                   "-DUNCHANGED=${ARG_UNCHANGED}" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake)
endfunction()

rockshed_expect_failure("cli: bad value is one line naming file, line and key"
  "bad_mass\\.toml:2: \\[block\\] mass: must be > 0 kg \\(got -2000\\)"
  COMMAND $<TARGET_FILE:rockshed> impact ${BAD}/bad_mass.toml --waveform ${CMAKE_CURRENT_BINARY_DIR}/bad.csv
          -o ${CMAKE_CURRENT_BINARY_DIR}/bad.txt
  FILES ${CMAKE_CURRENT_BINARY_DIR}/bad.csv ${CMAKE_CURRENT_BINARY_DIR}/bad.txt)

rockshed_expect_failure("cli: unstable paper scheme is an error with the limit, not a result"
  "unstable for this case: dt = 0\\.05 ms is not below the stability limit M/\\(ρ Vσ A'max\\) = 0\\.001166 ms"
  COMMAND $<TARGET_FILE:rockshed> impact ${BAD}/unstable_paper.toml --waveform ${CMAKE_CURRENT_BINARY_DIR}/unstable.csv
  FILES ${CMAKE_CURRENT_BINARY_DIR}/unstable.csv)

# --strict: a warning (here a 25 m fall given as "25 mm") is an error, nothing written;
# without it the same case runs and warns.
rockshed_expect_failure("cli: --strict turns a warning into an error and writes nothing"
  "--strict: the report carries [0-9]+ warnings?, so nothing is written: \\[impact\\] height 0\\.025 m is unusually small.*did you mean \"25 m\""
  COMMAND $<TARGET_FILE:rockshed> --strict impact ${BAD}/slip_height_mm.toml -o ${CMAKE_CURRENT_BINARY_DIR}/strict.txt
          -w ${CMAKE_CURRENT_BINARY_DIR}/strict.csv
  FILES ${CMAKE_CURRENT_BINARY_DIR}/strict.txt ${CMAKE_CURRENT_BINARY_DIR}/strict.csv)
rockshed_expect_failure("cli: --strict batch: a row's warning fails the batch"
  "--strict: the report carries [0-9]+ warnings?, so nothing is written: \\[impact\\] height 0\\.025 m"
  COMMAND $<TARGET_FILE:rockshed> --strict batch ${BAD}/slip_height_mm.toml -o ${CMAKE_CURRENT_BINARY_DIR}/strict_batch.txt
  FILES ${CMAKE_CURRENT_BINARY_DIR}/strict_batch.txt)
add_test(NAME "cli: --strict passes a case without a warning"
         COMMAND $<TARGET_FILE:rockshed> --strict impact ${EXAMPLES}/paper_5_2_type2.toml)
add_test(NAME "cli: without --strict the same slip runs and warns"
         COMMAND $<TARGET_FILE:rockshed> impact ${BAD}/slip_height_mm.toml)
set_tests_properties("cli: without --strict the same slip runs and warns" PROPERTIES
  PASS_REGULAR_EXPRESSION "! \\[impact\\] height 0\\.025 m is unusually small")

# Every output of one command is committed together or none: a report that cannot be
# written (a full disk: /dev/full) leaves no waveform, figure, packing file or folder.
if(EXISTS /dev/full)
  set(_set_out ${CMAKE_CURRENT_BINARY_DIR}/output_sets)
  file(MAKE_DIRECTORY ${_set_out})
  rockshed_expect_failure("cli: impact -w -p -o: a failing report leaves no waveform or figure"
    "cannot write /dev/full \\(-o\\): No space left on device"
    COMMAND $<TARGET_FILE:rockshed> impact ${EXAMPLES}/paper_5_2_type1.toml -w ${_set_out}/wf.csv
            -p ${_set_out}/wf.svg -o /dev/full
    FILES ${_set_out}/wf.csv ${_set_out}/wf.svg)
  rockshed_expect_failure("cli: dem pack --save: a failing report leaves no packing file"
    "cannot write /dev/full \\(-o\\): No space left on device"
    COMMAND $<TARGET_FILE:rockshed> dem pack ${EXAMPLES}/dem_small_box.toml -q
            --cache-dir ${CMAKE_CURRENT_BINARY_DIR}/dem_runs_cache --save ${_set_out}/packing.txt -o /dev/full
    FILES ${_set_out}/packing.txt)
  set_tests_properties("cli: dem pack --save: a failing report leaves no packing file" PROPERTIES
    RESOURCE_LOCK dem_runs_cache)
  rockshed_expect_failure("cli: dem impact --out: a failing report leaves no folder"
    "cannot write /dev/full \\(-o\\): No space left on device"
    COMMAND $<TARGET_FILE:rockshed> dem impact ${CMAKE_CURRENT_SOURCE_DIR}/cases/dem_small.toml -q
            --cache-dir ${CMAKE_CURRENT_BINARY_DIR}/dem_runs_cache --out ${_set_out}/out_small -o /dev/full
    FILES ${_set_out}/out_small)
  set_tests_properties("cli: dem impact --out: a failing report leaves no folder" PROPERTIES
    RESOURCE_LOCK dem_runs_cache)
endif()

rockshed_expect_failure("cli: missing case file"
  "case: File does not exist"
  COMMAND $<TARGET_FILE:rockshed> impact ${BAD}/no_such_case.toml)
include(${CMAKE_CURRENT_SOURCE_DIR}/case_files.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/case_inputs.cmake)

# The commands by concept: the wave speed and the design formulas, the DEM runs, the
# parameter studies (each file uses rockshed_expect_failure above).
include(${CMAKE_CURRENT_SOURCE_DIR}/wave_speed.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/dem_runs.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/dem_lammps.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/batch_uncertainty.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/numbers.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/finite_cushion.cmake)

add_test(NAME "cli: impact --plot writes an SVG figure"
         COMMAND sh -c "rm -f wave.svg && $<TARGET_FILE:rockshed> impact ${EXAMPLES}/paper_5_2_type2.toml --plot wave.svg >/dev/null && grep -c '<svg' wave.svg"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties("cli: impact --plot writes an SVG figure" PROPERTIES PASS_REGULAR_EXPRESSION "^1")
rockshed_expect_failure("cli: impact --plot with an unknown format writes nothing"
  "use \\.svg, \\.png or \\.pdf"
  COMMAND $<TARGET_FILE:rockshed> impact ${EXAMPLES}/paper_5_2_type2.toml --plot ${CMAKE_CURRENT_BINARY_DIR}/wave.gif
          --waveform ${CMAKE_CURRENT_BINARY_DIR}/gif_wave.csv
  FILES ${CMAKE_CURRENT_BINARY_DIR}/wave.gif ${CMAKE_CURRENT_BINARY_DIR}/gif_wave.csv)

# PLplot without its drivers: one error line (not PLplot's dozen and an abort), no file.
rockshed_expect_failure("cli: impact --plot without PLplot drivers is one error line"
  "plot: PLplot has no \"pngcairo\" driver"
  COMMAND ${CMAKE_COMMAND} -E env PLPLOT_DRV_DIR=${CMAKE_CURRENT_BINARY_DIR}/no_plplot_drivers
          $<TARGET_FILE:rockshed> impact ${EXAMPLES}/paper_5_2_type2.toml
          --plot ${CMAKE_CURRENT_BINARY_DIR}/nodriver.png -w ${CMAKE_CURRENT_BINARY_DIR}/nodriver.csv
  FILES ${CMAKE_CURRENT_BINARY_DIR}/nodriver.png ${CMAKE_CURRENT_BINARY_DIR}/nodriver.csv)

# The HTML report in a real headless browser (Debian's chromium; .ci/run installs it).
find_program(CHROMIUM_EXECUTABLE NAMES chromium chromium-browser)
if(CHROMIUM_EXECUTABLE)
  # The case, the figures it has at least, a regex the page must match.
  function(rockshed_report_test name figures expect)
    add_test(NAME "cli: report ${name} renders in chromium, every figure's text drawn, matches the JSON"
             COMMAND ${CMAKE_COMMAND} -DROCKSHED=$<TARGET_FILE:rockshed> -DCHROMIUM=${CHROMIUM_EXECUTABLE}
                     -DCASE=${EXAMPLES}/${name}.toml -DWORK=${CMAKE_CURRENT_BINARY_DIR}/html_${name}
                     -DFIGURES=${figures} "-DEXPECT=${expect}"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/html_report_check.cmake)
  endfunction()
  rockshed_report_test(paper_5_2_type2 1 "Equations and sources")
  rockshed_report_test(standard_2t_weight_3d 2 "σ = ρ Vσ v, F = σ A'")
  rockshed_report_test(compare_standard_2t_weight 2 "P = 2.108 .m g...2/3.*Japan Road Association, Rockfall Countermeasures Manual")
  rockshed_report_test(sweep_type2_mass_height 2 "<h2>Parameter sweep ..sweep..</h2>.*<h3>Common to every row</h3>.*<h2>Parameter sweep: F_f and F_t over both inputs</h2>.*F_t at height = 50 m")
  # The design values first, with F_f and F_t at the ends of Vσ's interval; the interval's
  # section; the transmitted-force model's equation and source filled in.
  rockshed_report_test(boulder_5t_sand_dry_density 2 "<h2>Design values</h2>.*F_f at the low end of Vσ.s 95 % interval.*<h2>Inputs</h2>.*<h2>Results at the ends of Vσ.s 95 % prediction interval.*F_t = 2 a .K ∗ N_d.*docs/model.md .The transmitted force.")
  rockshed_report_test(compare_natural_block_envelope 2 "<h2>Block postures: a natural block of M = 10 t.*flat face.*governing posture")
  # Three figures: the impact, the design formulas' bars, the Monte Carlo's histogram and
  # exceedance curve (F_f and F_t on one axis).
  rockshed_report_test(uncertainty_standard_2t_weight 3 "histogram and exceedance curve P.force ≥ x. of the peak force on the block F_f and of the force on the slab F_t.*<h2>Monte Carlo ..uncertainty..</h2>.*99 % quantile .95 % interval.*penetration S &gt; T .the block reaches the slab.")
else()
  message(STATUS "chromium not found: the browser test of `rockshed report` is not registered")
endif()

# A thin cushion (T = 0.25 m): the Hertz and Chinese penetrations (0.27, 0.33 m) go
# deeper than T and are flagged in compare's text and in the HTML report.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/thin_cushion_compare.toml
  "[block]\nmass = 2000.0\ndimension = \"3d\"\nshape = \"cap\"\ndiameter = 1.0\ncap_radius = 0.8\ncap_height = 0.175\n[impact]\nheight = 2.0\n[cushion]\ndensity = 1600.0\nthickness = 0.25\nwave_speed = 155.0\n[codes]\nfriction_angle = 35.0\nunit_weight = 18.0e3\ncontact_modulus = 2.667e6\n")
add_test(NAME "cli: compare flags every method whose penetration exceeds the cushion"
         COMMAND rockshed compare ${CMAKE_CURRENT_BINARY_DIR}/thin_cushion_compare.toml)
set_tests_properties("cli: compare flags every method whose penetration exceeds the cushion" PROPERTIES
  PASS_REGULAR_EXPRESSION "Warnings\n  ! General Hertz contact: penetration 0\\.273 m exceeds the cushion thickness T = 0\\.250 m: the block reaches the slab[^\n]*\n  ! Chinese tunnel-manual method: penetration 0\\.325 m exceeds the cushion thickness T = 0\\.250 m")
add_test(NAME "cli: report flags every method whose penetration exceeds the cushion"
         COMMAND sh -c "$<TARGET_FILE:rockshed> report ${CMAKE_CURRENT_BINARY_DIR}/thin_cushion_compare.toml -o thin.html && tr -d '\\n' < thin.html"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties("cli: report flags every method whose penetration exceeds the cushion" PROPERTIES
  PASS_REGULAR_EXPRESSION "<h2>Design values</h2>.*<h3>Warnings</h3>.*<li class=\"warning\">General Hertz contact: penetration 0\\.273 m exceeds the cushion thickness T = 0\\.250 m.*<li class=\"warning\">Chinese tunnel-manual method: penetration 0\\.325 m exceeds.*<figure")

add_test(NAME "example: compare a natural block as a sphere, a flat face and a corner"
         COMMAND rockshed compare ${EXAMPLES}/compare_natural_block_envelope.toml)
set_tests_properties("example: compare a natural block as a sphere, a flat face and a corner" PROPERTIES
  PASS_REGULAR_EXPRESSION "Block postures: a natural block of M = 10 t, ρ_rock = 2700 kg/m³[^\n]*\n[^\n]*\n  rounded side \\(sphere\\) +hemisphere: D = 1\\.920 m +[0-9.]+ +[0-9.]+ +[0-9.]+ +no +[0-9.]+ +quasi_static +no\n  flat face +flat: D = 1\\.746 m +[0-9.]+ +[0-9.]+ +[0-9.]+ +no +[0-9.]+ +first_wave +yes\n  corner +cone: D = 1\\.990 m, apex angle 84\\.57° +[0-9.]+ +[0-9.]+ +[0-9.]+ +no +[0-9.]+ +quasi_static +no\n.*governing posture +flat face\n  governing posture chosen by +the largest F_t of the finite cushion\n  governing load on the slab F_t, transmitted-force model +[0-9.]+ kN\n  governing load on the slab F_t, finite cushion +[0-9.]+ kN\n  governing peak force F_f +[0-9.]+ kN\n  largest peak force F_f +[0-9.]+ kN\n  smallest peak force F_f +[0-9.]+ kN\n  ratio largest / smallest F_f +[0-9.]+")
rockshed_expect_failure("cli: posture envelope on a 2D block is refused"
  "\\[block\\] posture: \"envelope\" is for a 3D block"
  COMMAND sh -c "sed 's/dimension = \"3d\"/dimension = \"2d\"/' ${EXAMPLES}/compare_natural_block_envelope.toml > ${CMAKE_CURRENT_BINARY_DIR}/natural_2d.toml && $<TARGET_FILE:rockshed> compare ${CMAKE_CURRENT_BINARY_DIR}/natural_2d.toml")

add_test(NAME "cli: compare --plot draws the peak forces"
         COMMAND sh -c "rm -f cmp.svg && $<TARGET_FILE:rockshed> compare ${EXAMPLES}/compare_standard_2t_weight.toml --plot cmp.svg >/dev/null && grep -c '<svg' cmp.svg"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties("cli: compare --plot draws the peak forces" PROPERTIES PASS_REGULAR_EXPRESSION "^1")
add_test(NAME "cli: list formulas shows the confidence marks"
         COMMAND rockshed list formulas)
set_tests_properties("cli: list formulas shows the confidence marks" PROPERTIES
  PASS_REGULAR_EXPRESSION "astra-2008 +FEDRO/ASTRA guideline +source not checked")

add_test(NAME "cli: bench without the DEM: model and formulas with their errors"
         COMMAND rockshed bench ${EXAMPLES}/paper_5_2_type2.toml ${EXAMPLES}/compare_standard_2t_weight.toml
                 --no-dem --repeats 3 -q --format json)
set_tests_properties("cli: bench without the DEM: model and formulas with their errors" PROPERTIES
  PASS_REGULAR_EXPRESSION "\"method\": \"paper scheme dt 0.05 ms \\(the paper's\\)\"")

# check --plot on the small DEM scene of dem_runs.cmake (its cache in the build tree).
add_test(NAME "cli: check --plot overlays the DEM and the model"
         COMMAND sh -c "rm -f check.svg && $<TARGET_FILE:rockshed> check ${CMAKE_CURRENT_SOURCE_DIR}/cases/dem_small.toml -q --cache-dir ${CMAKE_CURRENT_BINARY_DIR}/dem_runs_cache --plot check.svg >/dev/null && grep -c '<svg' check.svg"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties("cli: check --plot overlays the DEM and the model" PROPERTIES
  PASS_REGULAR_EXPRESSION "^1" RESOURCE_LOCK dem_runs_cache)

add_test(NAME "cli: batch --plot draws the sweep curves"
         COMMAND sh -c "rm -f sweep.svg && $<TARGET_FILE:rockshed> batch ${EXAMPLES}/sweep_type2_mass_height.toml --plot sweep.svg >/dev/null && grep -c '<svg' sweep.svg"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties("cli: batch --plot draws the sweep curves" PROPERTIES PASS_REGULAR_EXPRESSION "^1")

# One -f,--format option, from the table of formats, on every subcommand that writes a report.
foreach(sub "impact" "compare" "wave-speed;fit" "wave-speed;table" "dem;pack" "dem;impact" "dem;calibrate"
            "check" "batch" "uncertainty" "bench")
  string(REPLACE ";" " " name "${sub}")
  add_test(NAME "cli: ${name} has -f,--format with every report format" COMMAND rockshed ${sub} --help)
  set_tests_properties("cli: ${name} has -f,--format with every report format" PROPERTIES
    PASS_REGULAR_EXPRESSION "-f,--format TEXT:\\{text,markdown,csv,json\\}=text")
endforeach()
add_test(NAME "cli: dem pack writes Markdown (a format from the table)"
         COMMAND ${CMAKE_COMMAND} -E env ROCKSHED_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/dem_runs_cache
                 $<TARGET_FILE:rockshed> dem pack ${EXAMPLES}/dem_small_box.toml -q -f markdown)
set_tests_properties("cli: dem pack writes Markdown (a format from the table)" PROPERTIES
  PASS_REGULAR_EXPRESSION "^# DEM packing of .*\\| void ratio, interior window \\| 0\\.[0-9]+ \\|"
  RESOURCE_LOCK dem_runs_cache)

# Hostile environments for the outputs (README "What happens on bad input"): a planted
# symbolic link, a device or a pipe as the target, a full disk on stdout, a read-only folder.
foreach(case symlink-report symlink-waveform symlink-save device-save fifo-waveform full-stdout
             full-report-with-files read-only-folder replace-keeps-old-on-failure)
  add_test(NAME "cli: hostile outputs ${case}"
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/hostile_outputs.sh $<TARGET_FILE:rockshed>
                   ${EXAMPLES} ${CMAKE_CURRENT_BINARY_DIR}/hostile ${case})
  set_tests_properties("cli: hostile outputs ${case}" PROPERTIES SKIP_RETURN_CODE 77
                       RESOURCE_LOCK hostile_cache)
endforeach()

# Every report of every example, in every format, byte for byte as recorded (wall clock,
# date and paths removed): a change to a report must be deliberate. After an intended
# change: ROCKSHED_WRITE_SNAPSHOT=1 scripts/report_snapshot.sh build/release/src/cli/rockshed
# /tmp/snapshot tests/data/report_snapshot.sha256, and say why in the commit. Release
# builds only: the list was made with -O3 and other flags may round the last digit apart.
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  add_test(NAME "cli: every example's reports unchanged (report snapshot)"
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/report_snapshot.sh $<TARGET_FILE:rockshed>
                   ${CMAKE_CURRENT_BINARY_DIR}/report_snapshot ${PROJECT_SOURCE_DIR}/tests/data/report_snapshot.sha256)
  set_tests_properties("cli: every example's reports unchanged (report snapshot)" PROPERTIES
    PASS_REGULAR_EXPRESSION "reports unchanged" TIMEOUT 300)
endif()

# An output never replaces an input of the same command: the same file by identity,
# whatever the spelling (./, dir/../) or a symbolic link; exit status 2, nothing written.
set(_collide ${CMAKE_CURRENT_BINARY_DIR}/collide)
file(MAKE_DIRECTORY ${_collide}/sub)
configure_file(${EXAMPLES}/paper_5_2_type1.toml ${_collide}/X.toml COPYONLY)
configure_file(${EXAMPLES}/uncertainty_paper_type2.toml ${_collide}/unc.csv COPYONLY)
configure_file(${PROJECT_SOURCE_DIR}/data/seed_paper_table2.csv ${_collide}/table2.csv COPYONLY)
set(_with_data
  "[block]\nmass = 5000\ndimension = \"3d\"\nshape = \"hemisphere\"\ndiameter = 1.5\n"
  "[impact]\nheight = 30\n[cushion]\ndensity = 1600\nthickness = 1.2\n"
  "wave_speed = { data = \"table2.csv\", material = \"sand\", predictor = \"Dc\", value = 88.9 }\n")
file(WRITE ${_collide}/with_data.toml ${_with_data})
file(WRITE ${_collide}/template.toml ${_with_data})
file(WRITE ${_collide}/cases.csv "block.mass [t],impact.height [m]\n5,30\n2,10\n")
file(CREATE_LINK ${_collide}/X.toml ${_collide}/link.toml SYMBOLIC)
file(CREATE_LINK ${_collide}/X.toml ${_collide}/link.svg SYMBOLIC)
rockshed_expect_failure("cli: impact -o naming the case file is refused, exit 2, nothing written"
  "^rockshed: error: output -o '[^']*collide/X\\.toml' is the case file '[^']*collide/X\\.toml'; nothing written"
  COMMAND $<TARGET_FILE:rockshed> impact ${_collide}/X.toml -w ${_collide}/wf.csv -o ${_collide}/X.toml
  FILES ${_collide}/wf.csv UNCHANGED ${_collide}/X.toml RC 2)
rockshed_expect_failure("cli: impact --waveform naming the case file by another spelling is refused"
  "output --waveform '[^']*collide/sub/\\.\\./\\./X\\.toml' is the case file"
  COMMAND $<TARGET_FILE:rockshed> impact ${_collide}/X.toml --waveform ${_collide}/sub/.././X.toml
  UNCHANGED ${_collide}/X.toml RC 2)
rockshed_expect_failure("cli: impact --plot through a symbolic link to the case file is refused"
  "output --plot '[^']*collide/link\\.svg' is the case file '[^']*collide/X\\.toml'"
  COMMAND $<TARGET_FILE:rockshed> impact ${_collide}/X.toml --plot ${_collide}/link.svg
  UNCHANGED ${_collide}/X.toml RC 2)
rockshed_expect_failure("cli: impact read through a symbolic link, -o naming the file itself, is refused"
  "output -o '[^']*collide/X\\.toml' is the case file '[^']*collide/link\\.toml'"
  COMMAND $<TARGET_FILE:rockshed> impact ${_collide}/link.toml -o ${_collide}/X.toml
  UNCHANGED ${_collide}/X.toml RC 2)
rockshed_expect_failure("cli: impact -o naming the case's data table is refused"
  "output -o '[^']*collide/table2\\.csv' is the data table '[^']*table2\\.csv'; nothing written"
  COMMAND $<TARGET_FILE:rockshed> impact ${_collide}/with_data.toml -o ${_collide}/table2.csv
  UNCHANGED ${_collide}/table2.csv RC 2)
rockshed_expect_failure("cli: batch --table -o naming the --table CSV is refused"
  "output -o '[^']*collide/cases\\.csv' is the --table CSV"
  COMMAND $<TARGET_FILE:rockshed> batch ${_collide}/template.toml --table ${_collide}/cases.csv -f csv
          -o ${_collide}/cases.csv
  UNCHANGED ${_collide}/cases.csv ${_collide}/template.toml RC 2)
rockshed_expect_failure("cli: batch --table -o naming the template is refused"
  "output -o '[^']*collide/template\\.toml' is the template case file"
  COMMAND $<TARGET_FILE:rockshed> batch ${_collide}/template.toml --table ${_collide}/cases.csv
          -o ${_collide}/template.toml
  UNCHANGED ${_collide}/template.toml RC 2)
rockshed_expect_failure("cli: wave-speed fit -o naming the data file is refused"
  "output -o '[^']*collide/table2\\.csv' is the data table"
  COMMAND $<TARGET_FILE:rockshed> wave-speed fit ${_collide}/table2.csv --material sand -o ${_collide}/table2.csv
  UNCHANGED ${_collide}/table2.csv RC 2)
rockshed_expect_failure("cli: uncertainty --samples naming the case file is refused"
  "output --samples '[^']*collide/unc\\.csv' is the case file"
  COMMAND $<TARGET_FILE:rockshed> uncertainty ${_collide}/unc.csv -n 1000 --samples ${_collide}/unc.csv
  UNCHANGED ${_collide}/unc.csv RC 2)

# Before anything is written, the packing cache included: a DEM command whose output is
# an input is refused before its first DEM work, and leaves no cache entry (the cache
# folders are new; the refusal comes before the packing, so these take well under a second).
configure_file(${EXAMPLES}/dem_small_box.toml ${_collide}/dem_box.toml COPYONLY)
configure_file(${BAD}/dem_small.toml ${_collide}/dem_run.toml COPYONLY)
configure_file(${BAD}/dem_small.toml ${_collide}/run/case.toml COPYONLY)
file(COPY ${PROJECT_SOURCE_DIR}/tests/data/lammps3d/ DESTINATION ${_collide}/import3d)
file(REMOVE_RECURSE ${_collide}/cache_pack ${_collide}/cache_impact ${_collide}/cache_calibrate
     ${_collide}/cache_check ${_collide}/cache_export ${_collide}/cache_bench)
rockshed_expect_failure("cli: dem pack -o naming the case file writes no packing cache"
  "^rockshed: error: output -o '[^']*collide/dem_box\\.toml' is the case file '[^']*collide/dem_box\\.toml'; nothing written"
  COMMAND $<TARGET_FILE:rockshed> dem pack ${_collide}/dem_box.toml -q --cache-dir ${_collide}/cache_pack
          -o ${_collide}/dem_box.toml
  FILES ${_collide}/cache_pack UNCHANGED ${_collide}/dem_box.toml RC 2)
rockshed_expect_failure("cli: dem impact --base-profile naming the case file writes no packing cache"
  "^rockshed: error: output --base-profile '[^']*collide/dem_run\\.toml' is the case file"
  COMMAND $<TARGET_FILE:rockshed> dem impact ${_collide}/dem_run.toml -q --cache-dir ${_collide}/cache_impact
          --base-profile ${_collide}/dem_run.toml
  FILES ${_collide}/cache_impact UNCHANGED ${_collide}/dem_run.toml RC 2)
rockshed_expect_failure("cli: dem calibrate --emit-toml naming the case file writes no packing cache"
  "^rockshed: error: output --emit-toml '[^']*collide/dem_run\\.toml' is the case file"
  COMMAND $<TARGET_FILE:rockshed> dem calibrate ${_collide}/dem_run.toml -q --cache-dir ${_collide}/cache_calibrate
          --emit-toml ${_collide}/dem_run.toml
  FILES ${_collide}/cache_calibrate UNCHANGED ${_collide}/dem_run.toml RC 2)
rockshed_expect_failure("cli: check -o naming the case file writes no packing cache"
  "^rockshed: error: output -o '[^']*collide/sub/\\.\\./dem_run\\.toml' is the case file"
  COMMAND $<TARGET_FILE:rockshed> check ${_collide}/dem_run.toml -q --cache-dir ${_collide}/cache_check
          -o ${_collide}/sub/../dem_run.toml
  FILES ${_collide}/cache_check UNCHANGED ${_collide}/dem_run.toml RC 2)
rockshed_expect_failure("cli: dem export into the case's own folder as case.toml writes no packing cache"
  "^rockshed: error: output --out '[^']*collide/run/case\\.toml' is the case file '[^']*collide/run/case\\.toml'; nothing written"
  COMMAND $<TARGET_FILE:rockshed> dem export ${_collide}/run/case.toml -q --cache-dir ${_collide}/cache_export
          --out ${_collide}/run
  FILES ${_collide}/cache_export UNCHANGED ${_collide}/run/case.toml RC 2)
rockshed_expect_failure("cli: bench -o naming the case file writes no packing cache"
  "^rockshed: error: output -o '[^']*collide/dem_run\\.toml' is the case file"
  COMMAND $<TARGET_FILE:rockshed> bench ${_collide}/dem_run.toml --cache-dir ${_collide}/cache_bench
          -o ${_collide}/dem_run.toml
  FILES ${_collide}/cache_bench UNCHANGED ${_collide}/dem_run.toml RC 2)
# The packing cache is an output too: at the path of -o it is refused before it (or its
# folder) is written.
add_test(NAME "cli: dem pack -o at the packing cache's own path writes neither"
  COMMAND sh -c "rm -rf cache_at_o && key=$($<TARGET_FILE:rockshed> dem pack ${_collide}/dem_box.toml --no-cache -q -f json | sed -n 's/.*\"key\": \"\\([0-9a-f]*\\)\".*/\\1/p') && $<TARGET_FILE:rockshed> dem pack ${_collide}/dem_box.toml -q --cache-dir cache_at_o -o cache_at_o/dem-packing-$key.txt; echo exit=$?; ls cache_at_o"
  WORKING_DIRECTORY ${_collide})
set_tests_properties("cli: dem pack -o at the packing cache's own path writes neither" PROPERTIES
  PASS_REGULAR_EXPRESSION "^rockshed: error: output packing cache 'cache_at_o/dem-packing-[0-9a-f]+\\.txt' is output -o 'cache_at_o/dem-packing-[0-9a-f]+\\.txt' of this command. nothing written\nexit=2\nls: cannot access 'cache_at_o'")
# dem import reads the run folder's files: a report over one of them is refused.
rockshed_expect_failure("cli: dem import -o naming a file of the run folder is refused"
  "^rockshed: error: output -o '[^']*collide/import3d/samples\\.txt' is a file of the run folder"
  COMMAND $<TARGET_FILE:rockshed> dem import ${_collide}/import3d -o ${_collide}/import3d/samples.txt
  UNCHANGED ${_collide}/import3d/samples.txt RC 2)
# Only the files the import reads are its inputs: a report written into the folder before
# is replaced by the next import.
add_test(NAME "cli: dem import -o into the run folder twice: the first report is no input"
  COMMAND sh -c "rm -f report.txt && $<TARGET_FILE:rockshed> dem import . -f json -o report.txt && $<TARGET_FILE:rockshed> dem import . -o report.txt && head -1 report.txt"
  WORKING_DIRECTORY ${_collide}/import3d)
set_tests_properties("cli: dem import -o into the run folder twice: the first report is no input"
  PROPERTIES PASS_REGULAR_EXPRESSION "^[^{]")

# batch DIR leaves nothing out silently: every entry it does not run is a failed row with
# its reason, exit status 1, and the title counts the inputs found, run and failed.
add_test(NAME "cli: batch DIR lists every skipped entry as a failed row with its reason"
  COMMAND sh -c "rm -rf skips && mkdir -p skips/sub && cp ${EXAMPLES}/paper_5_2_type1.toml skips/a.toml && echo x > skips/b_notes.txt && ln -s missing.toml skips/c_dangling.toml && mkfifo skips/d_pipe.toml && $<TARGET_FILE:rockshed> batch skips -f csv -o skips.csv; echo exit=$?; $<TARGET_FILE:rockshed> batch skips 2>/dev/null | head -1; cat skips.csv"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties("cli: batch DIR lists every skipped entry as a failed row with its reason" PROPERTIES
  PASS_REGULAR_EXPRESSION "rockshed: error: batch: 4 of 5 rows failed \\(see the status column\\); row 2: skips/b_notes\\.txt: skipped: not a case file \\(\\*\\.toml\\)\nexit=1\nrockshed batch: 5 inputs found, 1 run, 4 failed; 5 rows, 4 failed[^\n]*\n.*\n1,skips/a\\.toml,2d,[^\n]*,ok,\n2,skips/b_notes\\.txt,[^\n]*,error,skips/b_notes\\.txt: skipped: not a case file \\(\\*\\.toml\\)\n3,skips/c_dangling\\.toml,[^\n]*,error,skips/c_dangling\\.toml: skipped: a dangling symbolic link\n4,skips/d_pipe\\.toml,[^\n]*,error,\"?skips/d_pipe\\.toml: skipped: not a regular file \\(a FIFO\\)\"?\n5,skips/sub,[^\n]*,error,\"?skips/sub: skipped: a folder \\(batch does not search sub-folders\\)")

# A closed or full stderr never aborts: the error line is lost, the exit status tells.
if(EXISTS /dev/full)
  add_test(NAME "cli: an error with stderr closed or full is exit 1, never an abort"
    COMMAND sh -c "$<TARGET_FILE:rockshed> impact ${BAD}/bad_mass.toml 2>&-; echo closed=$?; $<TARGET_FILE:rockshed> impact ${BAD}/bad_mass.toml 2>/dev/full; echo full=$?; $<TARGET_FILE:rockshed> impact --no-such-option 2>/dev/full; echo usage=$?")
  set_tests_properties("cli: an error with stderr closed or full is exit 1, never an abort" PROPERTIES
    PASS_REGULAR_EXPRESSION "^closed=1\nfull=1\nusage=2\n$")
  add_test(NAME "cli: progress and warnings on a full stderr: the run completes, exit 0"
    COMMAND sh -c "$<TARGET_FILE:rockshed> dem pack ${EXAMPLES}/dem_small_box.toml --no-cache -f json 2>/dev/full >full_pack.json; echo exit=$?; grep -c void_ratio full_pack.json; $<TARGET_FILE:rockshed> impact ${EXAMPLES}/paper_5_2_type1.toml -f json 2>&- >closed_impact.json; echo exit=$?; grep -c peak_force_N closed_impact.json"
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties("cli: progress and warnings on a full stderr: the run completes, exit 0" PROPERTIES
    PASS_REGULAR_EXPRESSION "^exit=0\n[1-9][0-9]*\nexit=0\n[1-9]")
endif()

# A control character in a name or a message is escaped on stderr: one line of text.
add_test(NAME "cli: control characters in a message are escaped, the error stays one line"
  COMMAND sh -c "$<TARGET_FILE:rockshed> impact \"$(printf 'no\\033[31m\\nsuch.toml')\" 2>&1 | wc -l; $<TARGET_FILE:rockshed> impact \"$(printf 'no\\033[31m\\nsuch.toml')\" 2>&1")
set_tests_properties("cli: control characters in a message are escaped, the error stays one line" PROPERTIES
  PASS_REGULAR_EXPRESSION "^1\nrockshed: error: [^\n]*no\\\\x1b\\[31m\\\\x0asuch\\.toml")

# Every row of bad_input_messages.md: a hostile input, run through the binary, and the
# words its one-line message must hold (file, line, key and the fix). Only the first
# three cells of a row are read here: the others hold ';' and unbalanced '[', which a
# CMake list would split or join.
set(_bad_table ${CMAKE_CURRENT_SOURCE_DIR}/bad_input_messages.md)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_bad_table})
file(READ ${_bad_table} _bad_text)
string(REGEX MATCHALL "\n\\| [0-9][0-9] \\| [^|\n]* \\| [^ |\n]* \\|" _bad_rows "${_bad_text}")
list(LENGTH _bad_rows _bad_count)
if(_bad_count LESS 57)
  message(FATAL_ERROR "bad_input_messages.md: ${_bad_count} rows read, expected at least 57")
endif()
foreach(_row IN LISTS _bad_rows)
  if(_row MATCHES "^\n\\| ([0-9][0-9]) \\| ([^|]*) \\| ([^ |]*) \\|")
    set(_id ${CMAKE_MATCH_1})
    add_test(NAME "cli: bad input ${_id} (${CMAKE_MATCH_2}, ${CMAKE_MATCH_3}) gives its message"
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/bad_input_messages.sh $<TARGET_FILE:rockshed>
                     ${_bad_table} ${EXAMPLES} ${CMAKE_CURRENT_BINARY_DIR}/bad_inputs ${_id})
    set_tests_properties("cli: bad input ${_id} (${CMAKE_MATCH_2}, ${CMAKE_MATCH_3}) gives its message"
                         PROPERTIES PASS_REGULAR_EXPRESSION "^held")
  endif()
endforeach()

# A control character in a case file's name reaches no report raw, in every format.
foreach(fmt text markdown csv json html batch)
  add_test(NAME "cli: a case file name with control characters is escaped in the ${fmt} report"
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/paths_in_reports.sh $<TARGET_FILE:rockshed>
                   ${EXAMPLES} ${CMAKE_CURRENT_BINARY_DIR}/paths_in_reports ${fmt})
  set_tests_properties("cli: a case file name with control characters is escaped in the ${fmt} report"
                       PROPERTIES SKIP_RETURN_CODE 77 PASS_REGULAR_EXPRESSION "^held")
endforeach()

# An empty output name is refused (it meant standard output for -o, no file for -w).
add_test(NAME "cli: an empty output file name is refused, nothing printed"
  COMMAND sh -c "$<TARGET_FILE:rockshed> impact ${EXAMPLES}/paper_5_2_type1.toml -o ''; echo exit=$?; $<TARGET_FILE:rockshed> impact ${EXAMPLES}/paper_5_2_type1.toml -w '' -o /dev/null; echo exit=$?")
set_tests_properties("cli: an empty output file name is refused, nothing printed" PROPERTIES
  PASS_REGULAR_EXPRESSION "^rockshed: error: --output: an empty file name \\(give a path, or - for standard output\\)[^\n]*\nexit=2\nrockshed: error: --waveform: an empty file name[^\n]*\nexit=2\n$")

# A report shows at most 10 000 sweep points: a bigger [sweep] is refused before it runs.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/big_sweep.toml
  "[block]\nmass = 2000.0\ndimension = \"2d\"\nshape = \"cap\"\ndiameter = 1.0\ncap_radius = 0.8\ncap_height = 0.175\n"
  "[impact]\nheight = 40.0\n[cushion]\ndensity = 2145.0\nwave_speed = 98.3\nthickness = 0.9\n"
  "[sweep]\nparameter = \"mass\"\nfrom = 1000.0\nto = 3000.0\nsteps = 100000\n"
  "[sweep.second]\nparameter = \"height\"\nfrom = 10.0\nto = 50.0\nsteps = 10\n")
rockshed_expect_failure("cli: report refuses a sweep of more points than a page shows"
  "big_sweep\\.toml: the \\[sweep\\] has 1000000 points; a report shows at most 10000 \\(run batch for more\\)"
  COMMAND $<TARGET_FILE:rockshed> report ${CMAKE_CURRENT_BINARY_DIR}/big_sweep.toml -o ${CMAKE_CURRENT_BINARY_DIR}/big_sweep.html
  FILES ${CMAKE_CURRENT_BINARY_DIR}/big_sweep.html)

# A FIFO named as a case file is refused at once (the parse would wait for a writer).
add_test(NAME "cli: a FIFO as the case file is one error line, never a hang"
  COMMAND sh -c "rm -f case_fifo.toml && mkfifo case_fifo.toml && $<TARGET_FILE:rockshed> impact case_fifo.toml; echo exit=$?"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties("cli: a FIFO as the case file is one error line, never a hang" PROPERTIES
  TIMEOUT 20
  PASS_REGULAR_EXPRESSION "^rockshed: error: case_fifo\\.toml: file: not a regular file \\(a pipe or a device is not a case file\\)\nexit=1\n$")

# A CSV report is one table: dem calibrate's is the definitions table, check's the models table
# (the other tables are in text, Markdown and JSON).
add_test(NAME "cli: dem calibrate and check give a CSV of their main table"
         COMMAND sh -c "a=$($<TARGET_FILE:rockshed> dem calibrate ${EXAMPLES}/dem_small_impact.toml -q -f csv --cache-dir ${CMAKE_CURRENT_BINARY_DIR}/dem_runs_cache | head -1) && b=$($<TARGET_FILE:rockshed> check ${EXAMPLES}/dem_small_impact.toml -q -f csv --cache-dir ${CMAKE_CURRENT_BINARY_DIR}/dem_runs_cache | head -1) && echo \"$a|$b\""
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties("cli: dem calibrate and check give a CSV of their main table" PROPERTIES
  PASS_REGULAR_EXPRESSION "^definition,wave_speed_m_s,[A-Za-z0-9_,]*recommended[|]name,wave_speed_m_s,[A-Za-z0-9_,]*slab_load_status"
  RESOURCE_LOCK dem_runs_cache)
