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
  PASS_REGULAR_EXPRESSION "rockshed: error: batch: 1 of 4 rows failed \\(see the status column\\)\nexit=1\nrow,case,[^\n]*\n1,[^\n]*a_type1_flat\\.toml,2d,[^\n]*,ok,\n2,[^\n]*b_type2_cap\\.toml,2d,[^\n]*,ok,\n3,[^\n]*c_standard_2t_weight_3d\\.toml,3d,[^\n]*,ok,\n4,[^\n]*d_fails_unstable_paper_scheme\\.toml,2d,,,,,,,,,,,,,,,,error,\"?the paper scheme is unstable for this case")

add_test(NAME "example: batch sweep grid (mass x height) in kN/m"
         COMMAND rockshed batch ${EXAMPLES}/sweep_type2_mass_height.toml)
set_tests_properties("example: batch sweep grid (mass x height) in kN/m" PROPERTIES
  PASS_REGULAR_EXPRESSION "batch: 15 rows, 0 failed.*peak force \\[kN/m\\].* 9  [^\n]*sweep_type2_mass_height\\.toml  mass = 2000 kg, height = 40 m +2d +3707\\.[0-9] ")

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
         COMMAND rockshed uncertainty ${EXAMPLES}/uncertainty_standard_2t_weight.toml --samples 20000)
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
