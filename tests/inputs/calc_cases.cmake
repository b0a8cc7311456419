# Malformed sinkhole-calc invocations. calc_bad(<name> MESSAGE <regex> ARGS <args...>): the
# regex names the flag (or subcommand) and the problem. Valid baselines that each case breaks:
#   permeability --dp "1 mm" --porosity 0.4
#   inflow-2d --k "1e-2 m/s" --pipe-radius "25 mm" --defect "3 mm" --sand-height "300 mm" --water-level "400 mm"
#   inflow-3d --k "1e-2 m/s" --pipe-radius "76 mm" --defect "20 mm" --sand-height "300 mm" --water-layer "200 mm"
#   beverloo --dim 3 --opening "20 mm" --dp "1 mm" --density "2650 kg/m^3" --porosity 0.4
function(calc_bad name)
  input_case(calc_${name} EXE sinkhole-calc ${ARGN})
endfunction()

# --- the command line itself
calc_bad(no_subcommand MESSAGE "subcommand is required" ARGS)
calc_bad(unknown_subcommand MESSAGE "unknown subcommand 'frobnicate'"
         ARGS frobnicate --dp "1 mm")
calc_bad(unknown_flag MESSAGE "--bogus" ARGS permeability --dp "1 mm" --porosity 0.4 --bogus 1)
calc_bad(missing_porosity MESSAGE "--porosity is required" ARGS permeability --dp "1 mm")
calc_bad(missing_dp MESSAGE "--dp is required" ARGS permeability --porosity 0.4)
calc_bad(flag_given_twice MESSAGE "--dp.*received 2" ARGS permeability --dp "1 mm" --dp "2 mm" --porosity 0.4)
calc_bad(flag_without_value MESSAGE "--porosity" ARGS permeability --dp "1 mm" --porosity)
calc_bad(json_error_prints_no_json MESSAGE "--dp must be > 0" ARGS --json permeability --dp "-1 mm" --porosity 0.4)

# --- unit strings
calc_bad(dp_without_unit MESSAGE "--dp: .*expected a length" ARGS permeability --dp 0.96 --porosity 0.4)
calc_bad(dp_wrong_unit MESSAGE "--dp: .*expected a length .* but got a velocity" ARGS permeability --dp "0.96 m/s" --porosity 0.4)
calc_bad(dp_unknown_unit MESSAGE "--dp: .*unknown unit 'parsec'" ARGS permeability --dp "0.96 parsec" --porosity 0.4)
calc_bad(dp_not_a_number MESSAGE "--dp: .*number is missing" ARGS permeability --dp "abc mm" --porosity 0.4)
calc_bad(dp_empty MESSAGE "--dp: .*number is missing" ARGS permeability --dp "<EMPTY>" --porosity 0.4)
calc_bad(dp_binary_garbage MESSAGE "--dp: cannot read quantity" ARGS permeability --dp "<GARBAGE>" --porosity 0.4)
calc_bad(dp_huge MESSAGE "--dp: .*out of range" ARGS permeability --dp "1e400 mm" --porosity 0.4)
calc_bad(dp_overflows_in_si MESSAGE "--dp: .*overflows" ARGS permeability --dp "1e308 km" --porosity 0.4)
calc_bad(dp_nan MESSAGE "--dp: .*not finite" ARGS permeability --dp "nan mm" --porosity 0.4)
calc_bad(dp_trailing_exponent MESSAGE "--dp: .*exponent must follow" ARGS permeability --dp "1 mm^" --porosity 0.4)
calc_bad(dp_exponent_out_of_range MESSAGE "--dp: .*out of range" ARGS permeability --dp "1 mm^99999" --porosity 0.4)
calc_bad(gamma_w_is_a_force MESSAGE "--gamma-w: .*expected a unit weight" ARGS permeability --dp "1 mm" --porosity 0.4 --gamma-w "10 kN")
calc_bad(k_is_a_length MESSAGE "--k: .*expected a velocity" ARGS inflow-2d --k "1e-2 m" --pipe-radius "25 mm" --defect "3 mm" --sand-height "300 mm" --water-level "400 mm")

# --- negative sizes and values out of range
calc_bad(dp_negative MESSAGE "--dp must be > 0" ARGS permeability --dp "-1 mm" --porosity 0.4)
calc_bad(dp_zero MESSAGE "--dp must be > 0" ARGS permeability --dp "0 mm" --porosity 0.4)
calc_bad(porosity_above_1 MESSAGE "--porosity must be in \\(0, 1\\)" ARGS permeability --dp "1 mm" --porosity 1.5)
calc_bad(porosity_1 MESSAGE "--porosity must be in \\(0, 1\\)" ARGS permeability --dp "1 mm" --porosity 1)
calc_bad(porosity_0 MESSAGE "--porosity must be in \\(0, 1\\)" ARGS permeability --dp "1 mm" --porosity 0)
calc_bad(porosity_negative MESSAGE "--porosity must be in \\(0, 1\\)" ARGS permeability --dp "1 mm" --porosity -0.1)
calc_bad(porosity_nan MESSAGE "--porosity must be in \\(0, 1\\)" ARGS permeability --dp "1 mm" --porosity nan)
calc_bad(porosity_not_a_number MESSAGE "--porosity" ARGS permeability --dp "1 mm" --porosity abc)
calc_bad(porosity_with_a_unit MESSAGE "--porosity" ARGS permeability --dp "1 mm" --porosity "0.4 mm")
calc_bad(gamma_w_negative MESSAGE "--gamma-w must be > 0" ARGS permeability --dp "1 mm" --porosity 0.4 --gamma-w "-9810 N/m^3")
calc_bad(pipe_radius_negative MESSAGE "--pipe-radius must be > 0" ARGS inflow-2d --k "1e-2 m/s" --pipe-radius "-25 mm" --defect "3 mm" --sand-height "300 mm" --water-level "400 mm")
calc_bad(defect_negative MESSAGE "--defect must be > 0" ARGS inflow-2d --k "1e-2 m/s" --pipe-radius "25 mm" --defect "-3 mm" --sand-height "300 mm" --water-level "400 mm")

# --- inconsistent geometry
calc_bad(inflow_2d_defect_larger_than_cover MESSAGE "--defect" ARGS inflow-2d --k "1e-2 m/s" --pipe-radius "25 mm" --defect "2 m" --sand-height "300 mm" --water-level "400 mm")
calc_bad(inflow_2d_sand_below_pipe_crown MESSAGE "--sand-height must be > --pipe-radius" ARGS inflow-2d --k "1e-2 m/s" --pipe-radius "25 mm" --defect "3 mm" --sand-height "10 mm" --water-level "400 mm")
calc_bad(inflow_2d_water_below_sand MESSAGE "--water-level must be >= --sand-height" ARGS inflow-2d --k "1e-2 m/s" --pipe-radius "25 mm" --defect "3 mm" --sand-height "300 mm" --water-level "100 mm")
calc_bad(inflow_2d_unknown_form MESSAGE "--form: bogus" ARGS inflow-2d --k "1e-2 m/s" --pipe-radius "25 mm" --defect "3 mm" --sand-height "300 mm" --water-level "400 mm" --form bogus)
calc_bad(inflow_3d_defect_larger_than_cover MESSAGE "--defect" ARGS inflow-3d --k "1e-2 m/s" --pipe-radius "76 mm" --defect "1 m" --sand-height "300 mm" --water-layer "200 mm")
calc_bad(inflow_3d_negative_water_layer MESSAGE "--water-layer" ARGS inflow-3d --k "1e-2 m/s" --pipe-radius "76 mm" --defect "20 mm" --sand-height "300 mm" --water-layer "-1 mm")
calc_bad(beverloo_dimension_4 MESSAGE "--dim: 4 not in" ARGS beverloo --dim 4 --opening "20 mm" --dp "1 mm" --density "2650 kg/m^3" --porosity 0.4)
calc_bad(beverloo_opening_below_k_dp MESSAGE "--opening" ARGS beverloo --dim 3 --opening "1 mm" --dp "1 mm" --density "2650 kg/m^3" --porosity 0.4)
calc_bad(beverloo_negative_density MESSAGE "--density" ARGS beverloo --dim 3 --opening "20 mm" --dp "1 mm" --density "-1 kg/m^3" --porosity 0.4)
calc_bad(beverloo_negative_constant MESSAGE "--C must be > 0" ARGS beverloo --dim 3 --opening "20 mm" --dp "1 mm" --density "2650 kg/m^3" --porosity 0.4 --C -1)
calc_bad(ratio_outside_fit_range MESSAGE "D/d_p = 1000 must be <= 53.6.*--defect" ARGS ratio --defect "1000 mm" --dp "1 mm")
calc_bad(reynolds_velocity_not_a_number MESSAGE "--velocity: .*number is missing" ARGS reynolds --velocity abc --dp "1 mm" --porosity 0.4)
calc_bad(reynolds_overflow_names_the_flags MESSAGE "--velocity and --dp give a non-finite"
         ARGS reynolds --velocity "1e300 m/s" --dp "1e300 m" --porosity 0.4)
