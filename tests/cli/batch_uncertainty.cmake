# batch and uncertainty through the real binary: batch (cases, a directory with a failing case,
# sweeps, slices), uncertainty (Monte Carlo), and their error paths.
set(STUDIES_OUT ${CMAKE_CURRENT_BINARY_DIR}/studies)
file(MAKE_DIRECTORY ${STUDIES_OUT})

# Cases with bad study tables, written here so the line numbers are visible.
set(_type2_head "[block]\nmass = 2000.0\ndimension = \"2d\"\nshape = \"cap\"\ndiameter = 1.0\ncap_radius = 0.8\ncap_height = 0.175\n[impact]\nheight = 40.0\n[cushion]\ndensity = 2145.0\nwave_speed = 98.3\nthickness = 0.9\n")
file(WRITE ${STUDIES_OUT}/bad_sweep.toml "${_type2_head}[sweep]\nparameter = \"mass\"\nvalues = [1000.0, -5.0]\n")
file(WRITE ${STUDIES_OUT}/bad_uncertainty.toml "${_type2_head}[uncertainty]\nsamples = 5000\n[uncertainty.mass]\ndistribution = \"normal\"\nstd = 100.0\ncov = 0.1\n")

# --- batch

add_test(NAME "example: batch examples/batch (one case fails in its row, exit 1, table complete)"
         COMMAND sh -c "$<TARGET_FILE:rockshed> batch ${EXAMPLES}/batch -f csv -o batch.csv; echo exit=$?; cat batch.csv"
         WORKING_DIRECTORY ${STUDIES_OUT})
set_tests_properties("example: batch examples/batch (one case fails in its row, exit 1, table complete)" PROPERTIES
  PASS_REGULAR_EXPRESSION "rockshed: error: batch: 1 of 4 rows failed \\(see the status column\\); row 4 \\([^\n]*d_fails_unstable_paper_scheme\\.toml\\): the paper scheme is unstable[^\n]*\nexit=1\nrow,case,[^\n]*\n1,[^\n]*a_type1_flat\\.toml,2d,[^\n]*,ok,\n2,[^\n]*b_type2_cap\\.toml,2d,[^\n]*,ok,\n3,[^\n]*c_standard_2t_weight_3d\\.toml,3d,[^\n]*,ok,\n4,[^\n]*d_fails_unstable_paper_scheme\\.toml,2d,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,,error,\"?the paper scheme is unstable for this case")

add_test(NAME "example: batch sweep grid (mass x height) in kN/m"
         COMMAND rockshed batch ${EXAMPLES}/sweep_type2_mass_height.toml)
set_tests_properties("example: batch sweep grid (mass x height) in kN/m" PROPERTIES
  PASS_REGULAR_EXPRESSION "batch: 1 input found, 1 run, 0 failed; 15 rows, 0 failed.*peak force \\[kN/m\\].* 9  [^\n]*sweep_type2_mass_height\\.toml  mass = 2000 kg, height = 40 m +2d +2\\.000 +40\\.000 +3707\\.[0-9] ")

add_test(NAME "example: batch sweep over a shape parameter (3D, kN)"
         COMMAND rockshed batch ${EXAMPLES}/sweep_standard_weight_cap_radius.toml -f json)
set_tests_properties("example: batch sweep over a shape parameter (3D, kN)" PROPERTIES
  PASS_REGULAR_EXPRESSION "\"rows_total\": 5,.*\"rows_failed\": 0,.*\"parameter\": \"cap_radius\",[ \n]*\"value\": 0.6,")

add_test(NAME "cli: batch table is the same for 1 and 2 threads"
         COMMAND sh -c "a=$($<TARGET_FILE:rockshed> batch ${EXAMPLES}/sweep_type2_mass_height.toml ${EXAMPLES}/batch -f csv -j 1); b=$($<TARGET_FILE:rockshed> batch ${EXAMPLES}/sweep_type2_mass_height.toml ${EXAMPLES}/batch -f csv -j 2); [ -n \"$a\" ] && [ \"$a\" = \"$b\" ] && echo identical")
set_tests_properties("cli: batch table is the same for 1 and 2 threads" PROPERTIES PASS_REGULAR_EXPRESSION "\nidentical\n$")

add_test(NAME "cli: batch --slice 1/3 runs rows 6-10 of 15, numbered globally"
         COMMAND rockshed batch ${EXAMPLES}/sweep_type2_mass_height.toml --slice 1/3 -f csv)
set_tests_properties("cli: batch --slice 1/3 runs rows 6-10 of 15, numbered globally" PROPERTIES
  PASS_REGULAR_EXPRESSION "^row,[^\n]*\n6,[^\n]*\n7,[^\n]*\n8,[^\n]*\n9,[^\n]*\n10,[^\n]*\n$")

add_test(NAME "cli: batch slices joined equal the whole batch"
         COMMAND sh -c "whole=$($<TARGET_FILE:rockshed> batch ${EXAMPLES}/sweep_type2_mass_height.toml -f csv); joined=$(for k in 0 1 2 3; do $<TARGET_FILE:rockshed> batch ${EXAMPLES}/sweep_type2_mass_height.toml -f csv --slice $k/4 | if [ $k = 0 ]; then cat; else tail -n +2; fi; done); [ \"$whole\" = \"$joined\" ] && echo joined-equals-whole")
set_tests_properties("cli: batch slices joined equal the whole batch" PROPERTIES PASS_REGULAR_EXPRESSION "^joined-equals-whole\n$")

rockshed_expect_failure("cli: batch bad slice"
  "--slice 3/3: expected K/N with 0 <= K < N"
  COMMAND $<TARGET_FILE:rockshed> batch ${EXAMPLES}/batch --slice 3/3 -o ${STUDIES_OUT}/slice.txt
  FILES ${STUDIES_OUT}/slice.txt)

# A case whose [sweep] is invalid is a failed row of the batch (the others run); the
# message names file, line, table and key.
add_test(NAME "cli: batch bad [sweep] value is a failed row naming file, line and key"
         COMMAND rockshed batch ${STUDIES_OUT}/bad_sweep.toml ${EXAMPLES}/paper_5_2_type2.toml)
set_tests_properties("cli: batch bad [sweep] value is a failed row naming file, line and key" PROPERTIES
  PASS_REGULAR_EXPRESSION "bad_sweep\\.toml:16: \\[sweep\\] values: item 2: must be > 0 kg \\(got -5\\).*batch: 1 of 2 rows failed")

# --- uncertainty

add_test(NAME "example: uncertainty paper type 2 (2D)"
         COMMAND rockshed uncertainty ${EXAMPLES}/uncertainty_paper_type2.toml -f json)
set_tests_properties("example: uncertainty paper type 2 (2D)" PROPERTIES
  PASS_REGULAR_EXPRESSION "\"samples\": 20000,.*\"rtol\": 1e-06,.*\"peak_force_N\": \\{.*\"probability\": 0.99,.*\"rejected_draws\": 0,")

add_test(NAME "example: uncertainty standard 2 t weight (3D, Vσ regression on Dc)"
         COMMAND rockshed uncertainty ${EXAMPLES}/uncertainty_standard_2t_weight.toml -n 20000)
set_tests_properties("example: uncertainty standard 2 t weight (3D, Vσ regression on Dc)" PROPERTIES
  PASS_REGULAR_EXPRESSION "20000 samples, seed 20261212, adaptive rtol = 1e-06.*wave_speed +regression Vσ = .*Student t scatter \\(ν = 4\\).*99 % quantile \\[95 % interval\\]")

add_test(NAME "cli: uncertainty is bit-identical for 1 and 2 threads"
         COMMAND sh -c "a=$($<TARGET_FILE:rockshed> uncertainty ${EXAMPLES}/uncertainty_paper_type2.toml -f json -j 1); b=$($<TARGET_FILE:rockshed> uncertainty ${EXAMPLES}/uncertainty_paper_type2.toml -f json -j 2); [ -n \"$a\" ] && [ \"$a\" = \"$b\" ] && echo identical")
set_tests_properties("cli: uncertainty is bit-identical for 1 and 2 threads" PROPERTIES PASS_REGULAR_EXPRESSION "^identical\n$")

rockshed_expect_failure("cli: uncertainty bad key names file, line and key, no report written"
  "bad_uncertainty\\.toml:19: \\[uncertainty\\.mass\\] cov: give either std \\(in kg\\) or cov \\(std/mean\\), one of them"
  COMMAND $<TARGET_FILE:rockshed> uncertainty ${STUDIES_OUT}/bad_uncertainty.toml -o ${STUDIES_OUT}/bad_mc.txt
  FILES ${STUDIES_OUT}/bad_mc.txt)

rockshed_expect_failure("cli: uncertainty on a case without [uncertainty]"
  "paper_5_2_type2\\.toml: no \\[uncertainty\\] table"
  COMMAND $<TARGET_FILE:rockshed> uncertainty ${EXAMPLES}/paper_5_2_type2.toml -o ${STUDIES_OUT}/none.txt
  FILES ${STUDIES_OUT}/none.txt)

# --- uncertainty: what an engineer quotes

# Dc ~ N(89.1, 3) % draws outside the data's [85.8, 95.8] %: refused as the deterministic
# run would refuse, unless the case allows extrapolation.
set(_sand_regression "[block]\nmass = 2000.0\ndimension = \"3d\"\nshape = \"hemisphere\"\ndiameter = 1.0\n[impact]\nheight = 2.0\n[cushion]\ndensity = 1600.0\nthickness = 0.9\nwave_speed = { data = \"${PROJECT_SOURCE_DIR}/data/seed_paper_table2.csv\", material = \"sand\", predictor = \"Dc\", value = 89.1")
set(_sand_mc "[uncertainty]\nsamples = 2000\n[uncertainty.wave_speed]\ndistribution = \"regression\"\n[uncertainty.wave_speed.predictor]\ndistribution = \"normal\"\nstd = 3.0\n")
file(WRITE ${STUDIES_OUT}/mc_extrapolates.toml "${_sand_regression} }\n${_sand_mc}")
file(WRITE ${STUDIES_OUT}/mc_extrapolation_allowed.toml "${_sand_regression}, allow_extrapolation = true }\n${_sand_mc}")

rockshed_expect_failure("cli: uncertainty refuses samples that extrapolate the regression, nothing written"
  "rockshed: error: [0-9]+ of 2000 Monte Carlo samples draw Dc outside the regression's data \\[85\\.8, 95\\.8\\] %"
  COMMAND $<TARGET_FILE:rockshed> uncertainty ${STUDIES_OUT}/mc_extrapolates.toml -o ${STUDIES_OUT}/mc_refused.txt --samples ${STUDIES_OUT}/mc_refused.csv
  FILES ${STUDIES_OUT}/mc_refused.txt ${STUDIES_OUT}/mc_refused.csv)

add_test(NAME "cli: uncertainty with allow_extrapolation counts and flags the extrapolated samples"
         COMMAND rockshed uncertainty ${STUDIES_OUT}/mc_extrapolation_allowed.toml)
set_tests_properties("cli: uncertainty with allow_extrapolation counts and flags the extrapolated samples" PROPERTIES
  PASS_REGULAR_EXPRESSION "samples with the density measure outside the regression's data +[1-9][0-9]*\n.*! [1-9][0-9]* samples \\([0-9.]+ %\\) used the wave-speed regression outside its data range")

add_test(NAME "cli: uncertainty gives P(S > T) and P(S > T/2) with Wilson intervals in text"
         COMMAND rockshed uncertainty ${EXAMPLES}/uncertainty_standard_2t_weight.toml -n 20000)
set_tests_properties("cli: uncertainty gives P(S > T) and P(S > T/2) with Wilson intervals in text" PROPERTIES
  PASS_REGULAR_EXPRESSION "95 % Wilson intervals\\)\n +event +samples +probability \\[%\\] +low \\[%\\] +high \\[%\\]\n +penetration S > T/2 +[0-9]+ +[0-9.]+ +[0-9.]+ +[0-9.]+\n +penetration S > T \\(the block reaches the slab\\) +[0-9]+ ")
add_test(NAME "cli: uncertainty gives the probabilities in markdown"
         COMMAND rockshed uncertainty ${EXAMPLES}/uncertainty_standard_2t_weight.toml -n 2000 -f markdown)
set_tests_properties("cli: uncertainty gives the probabilities in markdown" PROPERTIES
  PASS_REGULAR_EXPRESSION "\\| penetration S > T/2 \\| [0-9]+ \\| [0-9.]+ \\| [0-9.]+ \\| [0-9.]+ \\|")
add_test(NAME "cli: uncertainty gives the probabilities in JSON"
         COMMAND rockshed uncertainty ${EXAMPLES}/uncertainty_standard_2t_weight.toml -n 2000 -f json)
set_tests_properties("cli: uncertainty gives the probabilities in JSON" PROPERTIES
  PASS_REGULAR_EXPRESSION "\"probabilities\": \\[[ \n]*\\{[ \n]*\"event\": \"penetration S > T/2\",[ \n]*\"key\": \"p_penetration_over_half_thickness\",[ \n]*\"count\": [0-9]+,[ \n]*\"probability\": [0-9.e-]+,[ \n]*\"interval_low\": [0-9.e-]+,[ \n]*\"interval_high\": [0-9.e-]+")
add_test(NAME "cli: uncertainty gives the probabilities in CSV"
         COMMAND rockshed uncertainty ${EXAMPLES}/uncertainty_standard_2t_weight.toml -n 2000 -f csv)
set_tests_properties("cli: uncertainty gives the probabilities in CSV" PROPERTIES
  PASS_REGULAR_EXPRESSION "count,wilson_low,wilson_high\n.*\np_penetration_over_half_thickness,2000,[0-9.e-]+,[0-9.e-]+,,,,,,,[^\n]*,[0-9]+,[0-9.e-]+,[0-9.e-]+\np_penetration_over_thickness,2000,")
add_test(NAME "cli: uncertainty flags heavy-tailed outputs and prints their quantiles only"
         COMMAND rockshed uncertainty ${EXAMPLES}/uncertainty_standard_2t_weight.toml -n 20000)
set_tests_properties("cli: uncertainty flags heavy-tailed outputs and prints their quantiles only" PROPERTIES
  PASS_REGULAR_EXPRESSION "mean ± standard error +[0-9.]+ ± [0-9.]+ +heavy-tailed: quote the quantiles.*! penetration at the end of the wave is heavy-tailed \\(kurtosis [0-9.]+ > 20\\)")

# --samples FILE.csv: a row per sample with the drawn inputs and the outputs, written with
# the report; the same rows for any thread count.
add_test(NAME "cli: uncertainty --samples exports every sample's inputs and outputs"
         COMMAND sh -c "rm -f s1.csv s2.csv; $<TARGET_FILE:rockshed> uncertainty ${EXAMPLES}/uncertainty_standard_2t_weight.toml -n 2000 -j 1 --samples s1.csv -o r1.json -f json && $<TARGET_FILE:rockshed> uncertainty ${EXAMPLES}/uncertainty_standard_2t_weight.toml -n 2000 -j 2 --samples s2.csv > /dev/null && cmp s1.csv s2.csv && echo identical && wc -l < s1.csv && head -2 s1.csv"
         WORKING_DIRECTORY ${STUDIES_OUT})
set_tests_properties("cli: uncertainty --samples exports every sample's inputs and outputs" PROPERTIES
  PASS_REGULAR_EXPRESSION "^identical\n2001\nsample,height_m,density_kg_m3,Dc_percent,model_wave_speed_m_s,model_impact_velocity_m_s,model_thickness_m,peak_force_N,max_penetration_m,first_wave_duration_s,peak_transmitted_force_N,first_wave_complete,model_warning,extrapolated\n0,[0-9.]+,[0-9.]+,[0-9.]+,[0-9.]+,[0-9.]+,0\\.9,[0-9.]+,[0-9.]+,[0-9.]+,[0-9.]+,true,(true|false),(true|false)\n$")
rockshed_expect_failure("cli: uncertainty --samples needs a .csv name"
  "--samples takes a \\.csv file name"
  COMMAND $<TARGET_FILE:rockshed> uncertainty ${EXAMPLES}/uncertainty_standard_2t_weight.toml --samples 20000
  FILES ${STUDIES_OUT}/20000)

# --- batch --table: one case per row of a spreadsheet table on a template

add_test(NAME "example: batch --table runs a case per row, units in the header"
         COMMAND rockshed batch ${EXAMPLES}/table/template.toml --table ${EXAMPLES}/table/cases.csv -f csv)
set_tests_properties("example: batch --table runs a case per row, units in the header" PROPERTIES
  PASS_REGULAR_EXPRESSION "\n1,[^\n]*cases\\.csv:3,3d,,,,,,,5000,30,1600,[0-9.]+,1\\.2,1\\.5,[^\n]*,ok,\n2,[^\n]*cases\\.csv:4,3d,,,,,,,10000,20,[^\n]*\n3,[^\n]*cases\\.csv:5,3d,,,,,,,2000,10,")
file(WRITE ${STUDIES_OUT}/table_bad_unit.csv "block.mass [m]\n5\n")
rockshed_expect_failure("cli: batch --table refuses a unit of another quantity, nothing written"
  "table_bad_unit\\.csv:1: column \"block\\.mass \\[m\\]\": m is not a unit of \\[block\\] mass \\(kg\\); accepted: kg, t"
  COMMAND $<TARGET_FILE:rockshed> batch ${EXAMPLES}/table/template.toml --table ${STUDIES_OUT}/table_bad_unit.csv -o ${STUDIES_OUT}/table_bad.txt
  FILES ${STUDIES_OUT}/table_bad.txt)
file(WRITE ${STUDIES_OUT}/table_bad_row.csv "block.mass [t],impact.height\n5,30\n-2,10\n")
add_test(NAME "cli: batch --table: a bad row fails alone, naming the template's line"
         COMMAND rockshed batch ${EXAMPLES}/table/template.toml --table ${STUDIES_OUT}/table_bad_row.csv)
set_tests_properties("cli: batch --table: a bad row fails alone, naming the template's line" PROPERTIES
  PASS_REGULAR_EXPRESSION "batch: 2 inputs found, 2 run, 1 failed; 2 rows, 1 failed.* 1 [^\n]*table_bad_row\\.csv:2 [^\n]* ok\n +2 [^\n]*table_bad_row\\.csv:3 [^\n]*error \\([^\n]*template\\.toml \\(row 3 of table_bad_row\\.csv\\):9: \\[block\\] mass: must be > 0")
rockshed_expect_failure("cli: batch --table needs one template file"
  "--table: give one template case file"
  COMMAND $<TARGET_FILE:rockshed> batch ${EXAMPLES}/table/template.toml ${EXAMPLES}/paper_5_2_type2.toml --table ${EXAMPLES}/table/cases.csv)

# Status everywhere: a method that refused the case has a status in every format.
add_test(NAME "cli: compare -f csv: a refused model is a status with its reason, not a number"
         COMMAND sh -c "$<TARGET_FILE:rockshed> compare ${BAD}/unstable_paper.toml -f csv 2>/dev/null | grep '^\"seed paper model'")
set_tests_properties("cli: compare -f csv: a refused model is a status with its reason, not a number" PROPERTIES
  PASS_REGULAR_EXPRESSION ",model,false,,,,analytical model,.*,refused,\"the paper scheme is unstable")
rockshed_expect_failure("cli: compare with a refused model exits non-zero with one line"
  "compare: the model refused this case \\(see the status column\\)"
  COMMAND sh -c "$<TARGET_FILE:rockshed> compare ${BAD}/unstable_paper.toml -f json >/dev/null")
add_test(NAME "cli: bench -f csv: a refused paper scheme has the status refused"
         COMMAND rockshed bench ${BAD}/unstable_paper.toml --no-dem --repeats 1 -q -f csv)
set_tests_properties("cli: bench -f csv: a refused paper scheme has the status refused" PROPERTIES
  PASS_REGULAR_EXPRESSION "unstable_paper,model,paper scheme dt 0.05 ms \\(the paper's\\),,,,,,refused,")

# batch --pivot: a two-parameter sweep as one table of F_f and F_t; one axis is refused.
add_test(NAME "cli: batch --pivot gives F_f and F_t over both inputs of a grid"
         COMMAND rockshed batch ${EXAMPLES}/sweep_type2_mass_height.toml --pivot -f csv -j 2)
set_tests_properties("cli: batch --pivot gives F_f and F_t over both inputs of a grid" PROPERTIES
  PASS_REGULAR_EXPRESSION "^mass_kg,peak_force_N_height_10,peak_force_N_height_20,peak_force_N_height_30,peak_force_N_height_40,peak_force_N_height_50,peak_transmitted_force_N_height_10,[^\n]*\n1000,[0-9.]+,[0-9.]+,[0-9.]+,[0-9.]+,[0-9.]+,[0-9.]+,[0-9.]+,[0-9.]+,[0-9.]+,[0-9.]+\n2000,[^\n]*\n4000,[^\n]*\n$")
rockshed_expect_failure("cli: batch --pivot of a one-parameter sweep is refused, nothing written"
  "--pivot: needs one case with a two-parameter sweep"
  COMMAND $<TARGET_FILE:rockshed> batch ${EXAMPLES}/sweep_standard_weight_cap_radius.toml --pivot
          -o ${CMAKE_CURRENT_BINARY_DIR}/pivot_one_axis.txt
  FILES ${CMAKE_CURRENT_BINARY_DIR}/pivot_one_axis.txt)
# batch CSV: the design outputs of the load on the slab, its regime, Dc, and F_f / F_t at
# the ends of the regression's Vσ interval (the boulder's Dc = 88.9 %).
add_test(NAME "cli: batch CSV carries the slab load's spread, pressure, Π, regime, Dc and Vσ's interval ends"
         COMMAND rockshed batch ${EXAMPLES}/boulder_5t_sand_dry_density.toml -f csv)
set_tests_properties("cli: batch CSV carries the slab load's spread, pressure, Π, regime, Dc and Vσ's interval ends" PROPERTIES
  PASS_REGULAR_EXPRESSION "load_spread_half_width_50_m,load_spread_half_width_m,slab_axis_pressure_Pa,pulse_ratio,peak_force_at_wave_speed_low_N,peak_force_at_wave_speed_high_N,peak_transmitted_force_at_wave_speed_low_N,peak_transmitted_force_at_wave_speed_high_N,slab_load_regime,degree_of_compaction_percent,.*\n1,[^\n]*,ok,0\\.84[0-9]*,1\\.5[0-9]*,255[0-9.]+,1\\.82[0-9]*,321[0-9.]+,523[0-9.]+,602[0-9.]+,1009[0-9.]+,extrapolated \\(outside the calibrated range\\),88\\.8[0-9]*,")
# report -f text|markdown: the same sections as the page, the design values first.
add_test(NAME "cli: report -f markdown has the page's sections, the design values first"
         COMMAND rockshed report ${EXAMPLES}/boulder_5t_sand_dry_density.toml -f markdown -o -)
set_tests_properties("cli: report -f markdown has the page's sections, the design values first" PROPERTIES
  PASS_REGULAR_EXPRESSION "^# Impact force on the block: [^\n]*\n.*\n## Design values\n.*### Regime and validity.*### Warnings.*\n## Inputs\n.*\n## Results \\(first wave\\)\n.*\n## Results \\(load on the slab\\)\n.*\n## Results at the ends of Vσ's 95 % prediction interval.*\n## Figures\n.*\n## Design formulas side by side\n.*\n## Assumptions and limits\n")
rockshed_expect_failure("cli: report -f csv is refused (the results' CSV: impact, compare, batch)"
  "--format: csv not in \\{html,text,markdown\\}"
  COMMAND $<TARGET_FILE:rockshed> report ${EXAMPLES}/paper_5_2_type2.toml -f csv -o ${CMAKE_CURRENT_BINARY_DIR}/report.csv
  RC 2 FILES ${CMAKE_CURRENT_BINARY_DIR}/report.csv)
