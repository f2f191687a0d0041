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
  PASS_REGULAR_EXPRESSION "blocked: a file of that name exists\nx\n$" RESOURCE_LOCK dem_runs_cache)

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
  PASS_REGULAR_EXPRESSION "recommended Vsigma for the model \\| [0-9.]+ \\| m/s.*DEM: peak impact force \\(1 ms moving average\\) \\(mean over seeds\\) \\| [0-9.]+ \\| kN/m"
  SKIP_RETURN_CODE 77 RESOURCE_LOCK dem_runs_cache)

add_test(NAME "cli: dem impact --engine lammps refuses VTK snapshots"
         COMMAND rockshed dem impact ${DEMC}/dem_small.toml --engine lammps -q --cache-dir ${DEM_CACHE} --out ${LMP_OUT}/snap --snapshot-ms 5)
set_tests_properties("cli: dem impact --engine lammps refuses VTK snapshots" PROPERTIES
  PASS_REGULAR_EXPRESSION "VTK snapshots .* need --engine embedded" RESOURCE_LOCK dem_runs_cache)
