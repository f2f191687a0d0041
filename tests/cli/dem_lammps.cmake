# rockshed dem export | dem import | dem impact --engine lammps through the binary, on the
# small scene of dem_runs.cmake (its packing cache). The runs need `lmp` (Debian package
# lammps): without it they exit 77, which CTest reports as skipped.
set(LMP_OUT ${CMAKE_CURRENT_BINARY_DIR}/dem_lammps)

add_test(NAME "cli: dem export writes the LAMMPS run folder"
         COMMAND sh -c "rm -rf ${LMP_OUT}/export && $<TARGET_FILE:rockshed> dem export ${DEMC}/dem_small.toml -q --out ${LMP_OUT}/export --end-ms 30 --cache-dir ${DEM_CACHE} && ls ${LMP_OUT}/export | tr '\\n' ' ' && grep -c '^pair_coeff' ${LMP_OUT}/export/in.rockshed")
set_tests_properties("cli: dem export writes the LAMMPS run folder" PROPERTIES
  PASS_REGULAR_EXPRESSION "^README\\.md block\\.rockshed bodies\\.rockshed case\\.toml data\\.rockshed in\\.rockshed packing\\.rockshed rockshed\\.run run\\.sh 171\n$"
  RESOURCE_LOCK dem_runs_cache)

# The folder is written through the output set: over a file it fails and leaves nothing.
add_test(NAME "cli: dem export over a file writes nothing"
         COMMAND sh -c "mkdir -p ${LMP_OUT} && rm -rf ${LMP_OUT}/blocked && echo x > ${LMP_OUT}/blocked && ! $<TARGET_FILE:rockshed> dem export ${DEMC}/dem_small.toml -q --out ${LMP_OUT}/blocked --cache-dir ${DEM_CACHE} && cat ${LMP_OUT}/blocked")
set_tests_properties("cli: dem export over a file writes nothing" PROPERTIES
  PASS_REGULAR_EXPRESSION "blocked: a file of that name exists \\(--out [^)]*/blocked\\)\nx\n$" RESOURCE_LOCK dem_runs_cache)

# A folder that holds a finished run's outputs is refused, untouched: `dem import` would read
# the old run's outputs as the new scene's. 3D (no packing) and 2D.
add_test(NAME "cli: dem export refuses a folder holding a run's outputs (3D)"
         COMMAND sh -c "rm -rf ${LMP_OUT}/ran3d && mkdir -p ${LMP_OUT}/ran3d && echo old > ${LMP_OUT}/ran3d/complete.txt && ! $<TARGET_FILE:rockshed> dem export ${EXAMPLES}/dem3d_tiny_flat.toml -q --out ${LMP_OUT}/ran3d && ls ${LMP_OUT}/ran3d")
set_tests_properties("cli: dem export refuses a folder holding a run's outputs (3D)" PROPERTIES
  PASS_REGULAR_EXPRESSION "ran3d: holds complete\\.txt, an output of a LAMMPS run: `dem import` would read that run's outputs as this scene's.*\ncomplete\\.txt\n$")
add_test(NAME "cli: dem export refuses a folder holding a run's outputs (2D)"
         COMMAND sh -c "rm -rf ${LMP_OUT}/ran2d && mkdir -p ${LMP_OUT}/ran2d && echo old > ${LMP_OUT}/ran2d/steps.txt && ! $<TARGET_FILE:rockshed> dem export ${DEMC}/dem_small.toml -q --out ${LMP_OUT}/ran2d --cache-dir ${DEM_CACHE} && ls ${LMP_OUT}/ran2d")
set_tests_properties("cli: dem export refuses a folder holding a run's outputs (2D)" PROPERTIES
  PASS_REGULAR_EXPRESSION "ran2d: holds steps\\.txt, an output of a LAMMPS run.*\nsteps\\.txt\n$"
  RESOURCE_LOCK dem_runs_cache)

add_test(NAME "cli: dem import of a folder LAMMPS has not run names the missing file"
         COMMAND sh -c "rm -rf ${LMP_OUT}/unrun && $<TARGET_FILE:rockshed> dem export ${DEMC}/dem_small.toml -q --out ${LMP_OUT}/unrun --end-ms 30 --cache-dir ${DEM_CACHE} && $<TARGET_FILE:rockshed> dem import ${LMP_OUT}/unrun")
set_tests_properties("cli: dem import of a folder LAMMPS has not run names the missing file" PROPERTIES
  PASS_REGULAR_EXPRESSION "unrun/done\\.txt: missing: the run folder is incomplete"
  RESOURCE_LOCK dem_runs_cache)

add_test(NAME "cli: dem import after run.sh gives the dem impact JSON keys"
         COMMAND sh -c "command -v lmp >/dev/null || exit 77; rm -rf ${LMP_OUT}/run && $<TARGET_FILE:rockshed> dem export ${DEMC}/dem_small.toml -q --out ${LMP_OUT}/run --end-ms 30 --cache-dir ${DEM_CACHE} && sh ${LMP_OUT}/run/run.sh >/dev/null && $<TARGET_FILE:rockshed> dem import ${LMP_OUT}/run -f json")
set_tests_properties("cli: dem import after run.sh gives the dem impact JSON keys" PROPERTIES
  PASS_REGULAR_EXPRESSION "\"peak_impact_force_N\": [0-9.e+]+,.*\"peak_transmitted_force_N\": [0-9.e+]+,.*\"max_penetration_m\": [0-9.e+-]+,.*\"rebound_velocity_m_s\": [0-9.e+-]+,.*\"wave_speed_arrival_m_s\": [0-9.e+]+,.*\"runtime_s\": [0-9.e+-]+"
  SKIP_RETURN_CODE 77 RESOURCE_LOCK dem_runs_cache)

add_test(NAME "cli: dem impact --engine lammps -j 2 reports like the embedded engine"
         COMMAND sh -c "command -v lmp >/dev/null || exit 77; $<TARGET_FILE:rockshed> dem impact ${DEMC}/dem_small.toml --engine lammps -j 2 -q --cache-dir ${DEM_CACHE}")
set_tests_properties("cli: dem impact --engine lammps -j 2 reports like the embedded engine" PROPERTIES
  PASS_REGULAR_EXPRESSION "peak impact force F_f \\(1 ms moving average\\).*engine: LAMMPS"
  SKIP_RETURN_CODE 77 RESOURCE_LOCK dem_runs_cache)

add_test(NAME "cli: check --engine lammps runs the calibration's scenes with LAMMPS"
         COMMAND sh -c "command -v lmp >/dev/null || exit 77; $<TARGET_FILE:rockshed> check ${DEMC}/dem_small.toml --engine lammps -j 2 -q --cache-dir ${DEM_CACHE} -f markdown")
set_tests_properties("cli: check --engine lammps runs the calibration's scenes with LAMMPS" PROPERTIES
  PASS_REGULAR_EXPRESSION "recommended Vsigma for the model \\| [0-9.]+ \\| m/s.*DEM: peak impact force \\(1 ms moving average\\) \\(mean over seeds\\) \\| [0-9.]+ \\| kN/m.*DEM engine \\(--engine\\) \\| lammps \\|"
  SKIP_RETURN_CODE 77 RESOURCE_LOCK dem_runs_cache)

add_test(NAME "cli: dem impact --engine lammps refuses VTK snapshots"
         COMMAND rockshed dem impact ${DEMC}/dem_small.toml --engine lammps -q --cache-dir ${DEM_CACHE} --out ${LMP_OUT}/snap --snapshot-ms 5)
set_tests_properties("cli: dem impact --engine lammps refuses VTK snapshots" PROPERTIES
  PASS_REGULAR_EXPRESSION "VTK snapshots .* need --engine embedded" RESOURCE_LOCK dem_runs_cache)

# The 3D scene of a 3D case (docs/lammps-3d.md): export, import of the hand-made output
# (tests/data/lammps3d, its case.toml), and the whole run of the tiny example with `lmp`.
set(LMP3D_CASE ${PROJECT_SOURCE_DIR}/examples/dem3d_tiny_flat.toml)
add_test(NAME "cli: dem export of a 3D case writes the 3D run folder"
         COMMAND sh -c "rm -rf ${LMP_OUT}/export3d && $<TARGET_FILE:rockshed> dem export ${LMP3D_CASE} --engine lammps -q --out ${LMP_OUT}/export3d && ls ${LMP_OUT}/export3d | tr '\\n' ' ' && grep -c '^write_restart' ${LMP_OUT}/export3d/pour.in")
set_tests_properties("cli: dem export of a 3D case writes the 3D run folder" PROPERTIES
  PASS_REGULAR_EXPRESSION "^README\\.txt case\\.toml impact\\.in pour\\.in run\\.sh 1\n$")

add_test(NAME "cli: dem export of a 3D case over a file writes nothing"
         COMMAND sh -c "mkdir -p ${LMP_OUT} && rm -rf ${LMP_OUT}/blocked3d && echo x > ${LMP_OUT}/blocked3d && ! $<TARGET_FILE:rockshed> dem export ${LMP3D_CASE} -q --out ${LMP_OUT}/blocked3d && cat ${LMP_OUT}/blocked3d")
set_tests_properties("cli: dem export of a 3D case over a file writes nothing" PROPERTIES
  PASS_REGULAR_EXPRESSION "blocked3d: a file of that name exists \\(--out [^)]*/blocked3d\\)\nx\n$")

add_test(NAME "cli: dem import of an unrun 3D folder names the missing file"
         COMMAND sh -c "rm -rf ${LMP_OUT}/unrun3d && $<TARGET_FILE:rockshed> dem export ${LMP3D_CASE} -q --out ${LMP_OUT}/unrun3d && $<TARGET_FILE:rockshed> dem import ${LMP_OUT}/unrun3d")
set_tests_properties("cli: dem import of an unrun 3D folder names the missing file" PROPERTIES
  PASS_REGULAR_EXPRESSION "unrun3d/samples\\.txt: missing: the 3D run did not finish")

add_test(NAME "cli: dem import of the hand-made 3D output gives the 3D JSON keys"
         COMMAND rockshed dem import ${PROJECT_SOURCE_DIR}/tests/data/lammps3d -f json)
set_tests_properties("cli: dem import of the hand-made 3D output gives the 3D JSON keys" PROPERTIES
  PASS_REGULAR_EXPRESSION "\"peak_impact_force_N\": 160000,.*\"peak_transmitted_dynamic_N\": 1800,.*\"slab_pressure_radius_50_m\": 0\\.7071[0-9]*,.*\"slab_pressure_radius_90_m\": 1\\.7677[0-9]*,.*\"slab_pressure_at_peak\": \\[")

# -q / --quiet as dem impact's: nothing on stderr; without it, the case as dem impact says it.
add_test(NAME "cli: dem import -q says nothing on stderr, without -q the 3D scene"
         COMMAND sh -c "$<TARGET_FILE:rockshed> dem import ${PROJECT_SOURCE_DIR}/tests/data/lammps3d -q -f json 2>&1 >/dev/null | wc -c && $<TARGET_FILE:rockshed> dem import ${PROJECT_SOURCE_DIR}/tests/data/lammps3d --quiet -f json 2>&1 >/dev/null | wc -c && $<TARGET_FILE:rockshed> dem import ${PROJECT_SOURCE_DIR}/tests/data/lammps3d -f json 2>&1 >/dev/null")
set_tests_properties("cli: dem import -q says nothing on stderr, without -q the 3D scene" PROPERTIES
  PASS_REGULAR_EXPRESSION "^0\n0\nrockshed dem \\(lammps 3D\\): imported from [^\n]*tests/data/lammps3d: [0-9]+ grains poured")
add_test(NAME "cli: dem import -q of a 2D folder LAMMPS has not run names the missing file"
         COMMAND sh -c "rm -rf ${LMP_OUT}/unrunq && $<TARGET_FILE:rockshed> dem export ${DEMC}/dem_small.toml -q --out ${LMP_OUT}/unrunq --end-ms 30 --cache-dir ${DEM_CACHE} && $<TARGET_FILE:rockshed> dem import -q ${LMP_OUT}/unrunq")
set_tests_properties("cli: dem import -q of a 2D folder LAMMPS has not run names the missing file" PROPERTIES
  PASS_REGULAR_EXPRESSION "unrunq/done\\.txt: missing: the run folder is incomplete"
  RESOURCE_LOCK dem_runs_cache)

foreach(fmt text markdown csv)
  add_test(NAME "cli: dem import of the hand-made 3D output as ${fmt}"
           COMMAND rockshed dem import ${PROJECT_SOURCE_DIR}/tests/data/lammps3d -f ${fmt})
endforeach()
set_tests_properties("cli: dem import of the hand-made 3D output as text" PROPERTIES
  PASS_REGULAR_EXPRESSION "peak impact force F_f \\(1 ms moving average\\) +160\\.0 kN")
set_tests_properties("cli: dem import of the hand-made 3D output as markdown" PROPERTIES
  PASS_REGULAR_EXPRESSION "\\| r from \\[m\\] \\| r to \\[m\\] \\|")
set_tests_properties("cli: dem import of the hand-made 3D output as csv" PROPERTIES
  PASS_REGULAR_EXPRESSION "slab_pressure_radius_90_m,1\\.7677")

add_test(NAME "cli: dem impact of a 3D case refuses the embedded engine"
         COMMAND rockshed dem impact ${LMP3D_CASE} -q)
set_tests_properties("cli: dem impact of a 3D case refuses the embedded engine" PROPERTIES
  PASS_REGULAR_EXPRESSION "the embedded DEM is 2D .* runs with --engine lammps")

add_test(NAME "cli: dem impact --engine lammps -j 2 runs the tiny 3D example"
         COMMAND sh -c "command -v lmp >/dev/null || exit 77; rm -rf ${LMP_OUT}/impact3d && $<TARGET_FILE:rockshed> dem impact ${LMP3D_CASE} --engine lammps -j 2 -q -f json --out ${LMP_OUT}/impact3d && $<TARGET_FILE:rockshed> dem import ${LMP_OUT}/impact3d -f csv")
set_tests_properties("cli: dem impact --engine lammps -j 2 runs the tiny 3D example" PROPERTIES
  PASS_REGULAR_EXPRESSION "\"peak_impact_force_N\": [0-9.e+]+,.*\"max_penetration_m\": [0-9.e+-]+,.*\"slab_pressure_radius_50_m\": [0-9.e+]+,.*key,value\nvelocity_m_s,20\npeak_impact_force_N"
  SKIP_RETURN_CODE 77 TIMEOUT 600)

add_test(NAME "cli: the 2D-only options are refused for a 3D case"
         COMMAND sh -c "$<TARGET_FILE:rockshed> dem export ${LMP3D_CASE} -q --out ${LMP_OUT}/end3d --end-ms 5; $<TARGET_FILE:rockshed> dem impact ${LMP3D_CASE} --engine lammps -q --snapshot-ms 5; test ! -e ${LMP_OUT}/end3d && echo nothing-written")
set_tests_properties("cli: the 2D-only options are refused for a 3D case" PROPERTIES
  PASS_REGULAR_EXPRESSION "--end-ms, --settle-ms and --mass-classes are for 2D cases.*--snapshot-ms and --base-profile are for 2D cases.*nothing-written")

# dem pack on a 3D case: the pour and settle in LAMMPS (pour.in only), never a silent 2D
# packing; the 2D case has no LAMMPS pour (its LAMMPS scene runs on the embedded packing).
# The tiny example's aimed pour reaches its target e = 0.65 within the tolerance 0.05 (e in
# [0.60, 0.70]) and rests: no warning.
add_test(NAME "cli: dem pack of a 3D case refuses the embedded engine"
         COMMAND rockshed dem pack ${LMP3D_CASE} -q)
set_tests_properties("cli: dem pack of a 3D case refuses the embedded engine" PROPERTIES
  PASS_REGULAR_EXPRESSION "the embedded DEM is 2D .* is poured with --engine lammps")
add_test(NAME "cli: dem pack --engine lammps of a 2D case is refused with the reason"
         COMMAND rockshed dem pack ${DEMC}/dem_small.toml --engine lammps -q --cache-dir ${DEM_CACHE})
set_tests_properties("cli: dem pack --engine lammps of a 2D case is refused with the reason" PROPERTIES
  PASS_REGULAR_EXPRESSION "the 2D LAMMPS scene runs on the embedded packing itself"
  RESOURCE_LOCK dem_runs_cache)
add_test(NAME "cli: dem pack --engine lammps pours the tiny 3D example and keeps its folder"
         COMMAND sh -c "command -v lmp >/dev/null || exit 77; rm -rf ${LMP_OUT}/pack3d && $<TARGET_FILE:rockshed> dem pack ${LMP3D_CASE} --engine lammps -q -f json --out ${LMP_OUT}/pack3d && ls ${LMP_OUT}/pack3d | tr '\\n' ' '")
set_tests_properties("cli: dem pack --engine lammps pours the tiny 3D example and keeps its folder" PROPERTIES
  PASS_REGULAR_EXPRESSION "\"sand_spheres\": [1-9][0-9]*,.*\"dry_density_kg_m3\": [0-9.e+]+,.*\"void_ratio\": 0\\.(6[0-9]*|70*),.*\"target_void_ratio\": 0\\.65,.*\"warnings\": \\[\\],.*settle_report\\.txt settled\\.restart"
  SKIP_RETURN_CODE 77 TIMEOUT 600)

# dem calibrate with LAMMPS: the three definitions over the seeds, each run by LAMMPS; the
# k_n search (a target Vσ) reruns the embedded DEM and is refused with LAMMPS.
add_test(NAME "cli: dem calibrate --engine lammps runs the seeds with LAMMPS and names it"
         COMMAND sh -c "command -v lmp >/dev/null || exit 77; $<TARGET_FILE:rockshed> dem calibrate ${DEMC}/dem_small.toml --engine lammps -j 2 -q --cache-dir ${DEM_CACHE} -f json")
set_tests_properties("cli: dem calibrate --engine lammps runs the seeds with LAMMPS and names it" PROPERTIES
  PASS_REGULAR_EXPRESSION "\"wave_speed_recommended_m_s\": [0-9.e+]+,.*\"dem_engine\": \"lammps\""
  SKIP_RETURN_CODE 77 RESOURCE_LOCK dem_runs_cache TIMEOUT 900)
add_test(NAME "cli: dem calibrate --engine lammps with a target Vsigma is refused"
         COMMAND rockshed dem calibrate ${DEMC}/dem_small.toml --engine lammps --target-wave-speed 90 -q --cache-dir ${DEM_CACHE})
set_tests_properties("cli: dem calibrate --engine lammps with a target Vsigma is refused" PROPERTIES
  PASS_REGULAR_EXPRESSION "searches k_n with the embedded engine" RESOURCE_LOCK dem_runs_cache)

# Runs elsewhere (docs/dem.md "Runs elsewhere"): check --runs DIR exports the free falls
# (phase 1), refuses a folder of another case naming what differs, and, with `lmp`, runs
# both phases through run_all.sh to the report.
add_test(NAME "cli: check --runs exports the free falls first and writes no report"
         COMMAND sh -c "rm -rf ${LMP_OUT}/runs1 ${LMP_OUT}/runs1.txt && $<TARGET_FILE:rockshed> check ${DEMC}/dem_small.toml -q --seeds 1 --runs ${LMP_OUT}/runs1 --cache-dir ${DEM_CACHE} -o ${LMP_OUT}/runs1.txt 2>&1 && ls ${LMP_OUT}/runs1 | tr '\\n' ' ' && ls ${LMP_OUT}/runs1/free_fall_seed5 | tr '\\n' ' ' && test ! -e ${LMP_OUT}/runs1.txt && echo no-report")
set_tests_properties("cli: check --runs exports the free falls first and writes no report" PROPERTIES
  PASS_REGULAR_EXPRESSION "runs1: 1 of 1 LAMMPS runs to run \\(1 exported now, phase 1 of 2, the free falls\\).*\nREADME\\.md free_fall_seed5 run_all\\.sh README\\.md block\\.rockshed bodies\\.rockshed data\\.rockshed in\\.rockshed packing\\.rockshed rockshed\\.run run\\.sh no-report\n$"
  RESOURCE_LOCK dem_runs_cache)

add_test(NAME "cli: check --runs refuses a folder exported from another case, naming the key"
         COMMAND sh -c "rm -rf ${LMP_OUT}/runs2 && sed 's/^mass = 150.0/mass = 200.0/' ${DEMC}/dem_small.toml > ${LMP_OUT}/dem_small_heavier.toml && $<TARGET_FILE:rockshed> check ${DEMC}/dem_small.toml -q --seeds 1 --runs ${LMP_OUT}/runs2 --cache-dir ${DEM_CACHE} 2>/dev/null && ! $<TARGET_FILE:rockshed> check ${LMP_OUT}/dem_small_heavier.toml -q --seeds 1 --runs ${LMP_OUT}/runs2 --cache-dir ${DEM_CACHE}")
set_tests_properties("cli: check --runs refuses a folder exported from another case, naming the key" PROPERTIES
  PASS_REGULAR_EXPRESSION "runs2/free_fall_seed5/rockshed\\.run: the folder was exported from another case or scene: block_mass 150[.0-9]* \\(the case: (200|199\\.9)[.0-9]*\\)"
  RESOURCE_LOCK dem_runs_cache)

add_test(NAME "cli: dem calibrate --runs exports its free falls, and refuses a target"
         COMMAND sh -c "rm -rf ${LMP_OUT}/runs3 && $<TARGET_FILE:rockshed> dem calibrate ${DEMC}/dem_small.toml -q --seeds 2 --runs ${LMP_OUT}/runs3 --cache-dir ${DEM_CACHE} 2>&1 && ls ${LMP_OUT}/runs3 | tr '\\n' ' ' && ! $<TARGET_FILE:rockshed> dem calibrate ${DEMC}/dem_small.toml -q --runs ${LMP_OUT}/runs3 --target-wave-speed 100 --cache-dir ${DEM_CACHE}")
set_tests_properties("cli: dem calibrate --runs exports its free falls, and refuses a target" PROPERTIES
  PASS_REGULAR_EXPRESSION "2 of 2 LAMMPS runs to run \\(2 exported now, phase 1 of 2, the free falls\\).*README\\.md free_fall_seed5 free_fall_seed6 run_all\\.sh .*searches k_n with the embedded engine"
  RESOURCE_LOCK dem_runs_cache)

add_test(NAME "cli: check --runs after run_all.sh: phase 2, then the report from the imported runs"
         COMMAND sh -c "command -v lmp >/dev/null || exit 77; D=${LMP_OUT}/runs4; rm -rf $D && R=\"$<TARGET_FILE:rockshed> check ${DEMC}/dem_small.toml -q --seeds 1 --runs $D --cache-dir ${DEM_CACHE}\" && $R 2>/dev/null && sh $D/run_all.sh >/dev/null && $R 2>&1 && sh $D/run_all.sh >/dev/null && $R -f markdown")
set_tests_properties("cli: check --runs after run_all.sh: phase 2, then the report from the imported runs" PROPERTIES
  PASS_REGULAR_EXPRESSION "2 of 2 LAMMPS runs to run \\(2 exported now, phase 2 of 2, the constant-velocity loading runs.*recommended Vsigma for the model \\| [0-9.]+ \\| m/s.*DEM engine \\(--engine\\) \\| lammps \\|"
  SKIP_RETURN_CODE 77 RESOURCE_LOCK dem_runs_cache)
