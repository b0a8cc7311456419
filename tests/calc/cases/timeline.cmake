calc_case(timeline_3d ARGS timeline --dim 3 --dp "0.96 mm" --defect "9 mm" --pipe-radius "25 mm" --sand-height "150 mm"
          --porosity 0.4 --repose-angle "36 deg" --box-length "500 mm" --box-width "300 mm" --water-layer "100 mm"
          KEYS t_reach stop_reason)
calc_case(timeline_3d_truncated ARGS timeline --dim 3 --dp "0.96 mm" --defect "9 mm" --pipe-radius "25 mm"
          --sand-height "150 mm" --porosity 0.4 --repose-angle "36 deg" --box-length "500 mm" --box-width "300 mm"
          --water-layer "100 mm" --shape truncated --dt "0.5 s" KEYS t_reach stop_reason)
calc_case(timeline_2d ARGS timeline --dim 2 --dp "0.96 mm" --defect "3 mm" --pipe-radius "25 mm" --sand-height "250 mm"
          --porosity 0.4 --repose-angle "36 deg" --box-length "500 mm" --water-level "400 mm" --k "9.1e-3 m/s"
          KEYS t_reach stop_reason)
calc_error(timeline_3d_needs_layer ARGS timeline --dim 3 --dp "0.96 mm" --defect "9 mm" --pipe-radius "25 mm"
           --sand-height "150 mm" --porosity 0.4 --repose-angle "36 deg" --box-length "500 mm" --box-width "300 mm"
           MESSAGE "--water-layer is required with --dim 3")
calc_error(timeline_2d_wrong_datum ARGS timeline --dim 2 --dp "0.96 mm" --defect "3 mm" --pipe-radius "25 mm"
           --sand-height "250 mm" --porosity 0.4 --repose-angle "36 deg" --box-length "500 mm" --water-layer "100 mm"
           MESSAGE "--water-level is required with --dim 2")
calc_error(timeline_shape ARGS timeline --dim 3 --dp "0.96 mm" --defect "9 mm" --pipe-radius "25 mm" --sand-height "150 mm"
           --porosity 0.4 --repose-angle "36 deg" --box-length "500 mm" --box-width "300 mm" --water-layer "100 mm"
           --shape sphere MESSAGE "--shape")
calc_error(timeline_repose ARGS timeline --dim 3 --dp "0.96 mm" --defect "9 mm" --pipe-radius "25 mm" --sand-height "150 mm"
           --porosity 0.4 --repose-angle "95 deg" --box-length "500 mm" --box-width "300 mm" --water-layer "100 mm"
           MESSAGE "--repose-angle must be in")
calc_error(timeline_csv_unwritable ARGS timeline --dim 3 --dp "0.96 mm" --defect "9 mm" --pipe-radius "25 mm"
           --sand-height "150 mm" --porosity 0.4 --repose-angle "36 deg" --box-length "500 mm" --box-width "300 mm"
           --water-layer "100 mm" --csv /nonexistent-dir/t.csv MESSAGE "--csv: cannot open")
