calc_case(inflow_2d ARGS inflow-2d --k "9.1e-3 m/s" --pipe-radius "25 mm" --defect "3 mm" --sand-height "250 mm"
          --water-level "400 mm" KEYS q_w)
calc_case(inflow_2d_small ARGS inflow-2d --k "9.1e-3 m/s" --pipe-radius "25 mm" --defect "3 mm" --sand-height "250 mm"
          --water-level "400 mm" --form small-opening KEYS q_w)
calc_case(inflow_3d ARGS inflow-3d --k "9.1e-3 m/s" --pipe-radius "25 mm" --defect "9 mm" --sand-height "150 mm"
          --water-layer "100 mm" KEYS Q_w)
calc_error(inflow_2d_form ARGS inflow-2d --k "9.1e-3 m/s" --pipe-radius "25 mm" --defect "3 mm" --sand-height "250 mm"
           --water-level "400 mm" --form tiny MESSAGE "--form")
calc_error(inflow_2d_water_below_sand ARGS inflow-2d --k "9.1e-3 m/s" --pipe-radius "25 mm" --defect "3 mm"
           --sand-height "250 mm" --water-level "200 mm" MESSAGE "--water-level must be >= --sand-height")
calc_error(inflow_2d_opening_too_large ARGS inflow-2d --k "9.1e-3 m/s" --pipe-radius "25 mm" --defect "300 mm"
           --sand-height "60 mm" --water-level "100 mm" MESSAGE "must be < h_s - r.*--defect")
calc_error(inflow_3d_k_unit ARGS inflow-3d --k "9.1e-3 m" --pipe-radius "25 mm" --defect "9 mm" --sand-height "150 mm"
           --water-layer "100 mm" MESSAGE "--k: ")
calc_error(inflow_3d_negative_layer ARGS inflow-3d --k "9.1e-3 m/s" --pipe-radius "25 mm" --defect "9 mm"
           --sand-height "150 mm" --water-layer "-1 mm" MESSAGE "--water-layer must be >= 0")
