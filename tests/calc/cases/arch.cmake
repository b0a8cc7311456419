calc_case(arch_table_6_1 ARGS arch --dp "2.27 mm" --opening "25 mm" --porosity 0.35 --friction-angle "25.3 deg" KEYS arch theta_deg dtheta_deg M m parity_consistent R s0 q_integral q_approx)
calc_case(arch_none ARGS arch --dp "2 mm" --opening "5 mm" --porosity 0.35 --friction-angle "25 deg" KEYS arch theta_deg dtheta_deg M m parity_consistent R s0 q_integral q_approx)
calc_error(arch_friction_range ARGS arch --dp "2.27 mm" --opening "25 mm" --porosity 0.35 --friction-angle "95 deg" MESSAGE "--friction-angle must be in")
calc_error(arch_missing_opening ARGS arch --dp "2.27 mm" --porosity 0.35 --friction-angle "25 deg" MESSAGE "--opening")
