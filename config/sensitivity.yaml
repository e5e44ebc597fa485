# Sensitivity of the Chalmers validation to what the tests did not measure or measured doubtfully:
# f_t (2.8 vs 4.7 MPa), E (+-10 %), bottom bar depth (+-1 mm), the support bearing (roller radius
# 10 / 20 / 40 mm), the bond law (perfect bond; fib 2010 "all other bond conditions", named by
# the specimen's `bond` key) and the bars' flow stress (the thesis' multi-linear curve instead of
# linear hardening), for Series 2 (10 kg from 5 m) at 14 mm. Each variant is a specimen file of
# resources/specimens/chalmers-sensitivity/. About 35 minutes on 2 cores:
# `snakemake --profile workflow/profiles/default --configfile config/config.yaml config/sensitivity.yaml`.
study:
  name: "Sensitivity: Chalmers beam, 10 kg from 5 m"
  specimens: [S-base, S-ft-split, S-E-plus10, S-E-minus10, S-bars-up1mm, S-bars-down1mm, S-bearing-r10mm, S-bearing-r40mm, S-bond-perfect, S-bond-other, S-bar-curve]
  drop_heights: [5.0]
  spacings: [0.014]
  measurement: {deflection: mid_height_relative_to_support, force: weight_deceleration, frame_interval: 2.0e-4}
  end_time: 0.04
  residual_window: 0.01
sensitivity_base: S-base
results_dir: results/sensitivity
specimen_dir: resources/specimens/chalmers-sensitivity
materials_file: resources/materials_chalmers2018_sensitivity.yaml
experiments:
  measurements: resources/experiments/chalmers-2018/measurements.csv
  histories: resources/experiments/chalmers-2018/dic_histories.csv
verification:
  enabled: false
