calc_case(reynolds ARGS reynolds --velocity "0.006 m/s" --dp "1.5 mm" --porosity 0.4 KEYS l_pore re darcy_valid)
calc_error(reynolds_porosity ARGS reynolds --velocity "0.006 m/s" --dp "1.5 mm" --porosity 0 MESSAGE "--porosity must be in")
calc_error(reynolds_velocity_unit ARGS reynolds --velocity "0.006 m" --dp "1.5 mm" --porosity 0.4 MESSAGE "--velocity: ")
