# The finite cushion in the commands' reports (docs/finite-cushion-outputs.md) and the
# slab's p(r, t) as CSV (impact --slab-pressure).
set(FC_OUT ${CMAKE_CURRENT_BINARY_DIR}/finite_cushion)
set(FC_CASE ${PROJECT_SOURCE_DIR}/examples/standard_2t_weight_3d.toml)

add_test(NAME "cli: impact reports the finite cushion's keys beside the first wave"
         COMMAND rockshed impact ${FC_CASE} -f json)
set_tests_properties("cli: impact reports the finite cushion's keys beside the first wave" PROPERTIES
  PASS_REGULAR_EXPRESSION "\"peak_force_N\": [0-9.e+]+,.*\"cushion_regime\": \"(first_wave|reflected|quasi_static|reaches_slab)\",.*\"peak_force_finite_cushion_N\": [0-9.e+]+,.*\"penetration_finite_cushion_m\": [0-9.e+-]+,.*\"slab_pressure_radius_50_m\": [0-9.e+-]+,.*\"slab_pressure_radius_90_m\": [0-9.e+-]+,.*\"finite_cushion_status\": \"(ok|extrapolated \\(see the warnings\\))\"")

add_test(NAME "cli: impact --slab-pressure writes p(r, t) in SI with the report"
         COMMAND sh -c "mkdir -p ${FC_OUT} && rm -f ${FC_OUT}/p.csv && $<TARGET_FILE:rockshed> impact ${FC_CASE} --slab-pressure ${FC_OUT}/p.csv -o ${FC_OUT}/r.txt && sed -n '1p;3,4p' ${FC_OUT}/p.csv && awk -F, 'NR > 3 && $3 < 0 { bad = 1 } END { print (NR - 3) % 41, bad + 0 }' ${FC_OUT}/p.csv")
set_tests_properties("cli: impact --slab-pressure writes p(r, t) in SI with the report" PROPERTIES
  PASS_REGULAR_EXPRESSION "^# rockshed slab pressure p\\(r, t\\): case [^\n]*standard_2t_weight_3d\\.toml\nt_s,r_m,p_Pa,transmitted_force_N,bound\n0,0,[0-9.e+-]+,[0-9.e+-]+,0\n0 0\n$")

add_test(NAME "cli: compare lists the finite cushion's block force and load on the slab"
         COMMAND rockshed compare ${FC_CASE} -f json)
set_tests_properties("cli: compare lists the finite cushion's block force and load on the slab" PROPERTIES
  PASS_REGULAR_EXPRESSION "\"keyword\": \"model-finite\",.*\"peak_force_N\": [0-9.e+]+,.*\"keyword\": \"model-finite-slab\"")

add_test(NAME "cli: batch CSV carries the finite cushion's short columns"
         COMMAND rockshed batch ${PROJECT_SOURCE_DIR}/examples/sweep_standard_weight_cap_radius.toml -f csv)
set_tests_properties("cli: batch CSV carries the finite cushion's short columns" PROPERTIES
  PASS_REGULAR_EXPRESSION "cushion_regime,peak_force_finite_cushion_N,penetration_finite_cushion_m,peak_transmitted_force_finite_cushion_N,slab_pressure_radius_90_m")

add_test(NAME "cli: uncertainty carries the finite cushion's statistics and regimes"
         COMMAND rockshed uncertainty ${PROJECT_SOURCE_DIR}/examples/uncertainty_standard_2t_weight.toml -n 1000 -f json)
set_tests_properties("cli: uncertainty carries the finite cushion's statistics and regimes" PROPERTIES
  PASS_REGULAR_EXPRESSION "\"peak_force_finite_cushion_N\": \\{.*\"peak_transmitted_force_finite_cushion_N\": \\{.*\"finite_cushion_regimes\": \\[")
