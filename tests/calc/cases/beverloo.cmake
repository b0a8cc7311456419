calc_case(beverloo_3d ARGS beverloo --dim 3 --opening "10 mm" --dp "1.5 mm" --density "2650 kg/m^3" --porosity 0.4
          --C 0.264 --k-shape 2.5 KEYS mass_rate bulk_volume_rate solid_volume_rate)
calc_case(beverloo_2d ARGS beverloo --dim 2 --opening "9 mm" --dp "0.96 mm" --density "2600 kg/m^3" --porosity 0.4
          KEYS mass_rate bulk_volume_rate solid_volume_rate)
calc_error(beverloo_dim ARGS beverloo --dim 4 --opening "9 mm" --dp "0.96 mm" --density "2600 kg/m^3" --porosity 0.4
           MESSAGE "--dim")
calc_error(beverloo_closed_opening ARGS beverloo --dim 3 --opening "2 mm" --dp "1.5 mm" --density "2650 kg/m^3"
           --porosity 0.4 MESSAGE "--opening must be > k d_p")
calc_error(beverloo_density_unit ARGS beverloo --dim 3 --opening "10 mm" --dp "1.5 mm" --density "2650 kg" --porosity 0.4
           MESSAGE "--density: ")
