%YAML:1.0
---
format: vigil-object-tree-2
features:
   - d_half_cylinder
   - d_prism
   - d_cuboid
   - template_margin
   - curvature
   - valid_fraction
   - elongation
   - length_m
   - width_m
   - albedo
   - chroma_b
   - chroma_g
   - brightness
   - texture
classes:
   - bench
   - shelter
   - dustbin
   - knife
   - umbrella
sized:
   leaf_shares: !!opencv-matrix
      rows: 19
      cols: 5
      dt: f
      data: [ 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 5.00000000e-01, 0.,
          5.00000000e-01, 0., 0., 0., 0., 0., 0., 1., 0., 0., 0., 0., 0.,
          0., 0., 0., 1., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
          0., 0., 0., 0., 0., 0., 0., 0., 0., 1., 0., 0., 0., 0.,
          6.66666687e-01, 0., 0., 0., 3.33333343e-01, 0., 0., 0., 1., 0.,
          0., 0., 0., 0., 0., 1., 0., 0., 0., 0., 0., 0., 0., 0., 0., 1.,
          0., 0., 0., 0., 0., 0., 1., 0., 0., 0., 1., 0., 0., 0. ]
   tree:
      format: 3
      is_classifier: 1
      var_all: 15
      var_count: 14
      ord_var_count: 14
      cat_var_count: 1
      training_params:
         use_surrogates: 0
         max_categories: 5
         regression_accuracy: 9.9999997764825821e-03
         max_depth: 8
         min_sample_count: 4
         cross_validation_folds: 0
      global_var_idx: 1
      var_idx: [ 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13 ]
      var_type: [ 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1 ]
      cat_ofs: [ 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
          0, 0, 0, 0, 0, 0, 0, 0, 0 ]
      class_labels: [ 0, 1, 2, 3, 4 ]
      missing_subst: [ 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
          0., 0., 0. ]
      nodes:
         -
            depth: 0
            value: 0.
            norm_class_idx: 0
            splits:
               - { var:11, quality:8.5042381286621094e+01,
                   le:3.2093566656112671e-01 }
         -
            depth: 1
            value: 4.
            norm_class_idx: 4
            splits:
               - { var:6, quality:45., le:3.9431612491607666e+00 }
         -
            depth: 2
            value: 0.
            norm_class_idx: 0
         -
            depth: 2
            value: 4.
            norm_class_idx: 4
         -
            depth: 1
            value: 0.
            norm_class_idx: 0
            splits:
               - { var:8, quality:8.1198348999023438e+01,
                   le:4.9406398087739944e-02 }
         -
            depth: 2
            value: 3.
            norm_class_idx: 3
         -
            depth: 2
            value: 0.
            norm_class_idx: 0
            splits:
               - { var:7, quality:7.7549453735351562e+01,
                   le:2.1157879829406738e+00 }
         -
            depth: 3
            value: 0.
            norm_class_idx: 0
            splits:
               - { var:8, quality:7.1527305603027344e+01,
                   le:3.7451648712158203e-01 }
         -
            depth: 4
            value: 0.
            norm_class_idx: 0
            splits:
               - { var:13, quality:5.1039215087890625e+01,
                   le:5.1787441968917847e-01 }
         -
            depth: 5
            value: 0.
            norm_class_idx: 0
            splits:
               - { var:1, quality:4.9666667938232422e+01,
                   le:5.1591277122497559e-01 }
         -
            depth: 6
            value: 0.
            norm_class_idx: 0
         -
            depth: 6
            value: 0.
            norm_class_idx: 0
         -
            depth: 5
            value: 3.
            norm_class_idx: 3
         -
            depth: 4
            value: 2.
            norm_class_idx: 2
            splits:
               - { var:4, quality:3.6066665649414062e+01,
                   le:-4.2403236031532288e-02 }
         -
            depth: 5
            value: 0.
            norm_class_idx: 0
         -
            depth: 5
            value: 2.
            norm_class_idx: 2
            splits:
               - { var:0, quality:30., le:6.3780099153518677e-02 }
         -
            depth: 6
            value: 0.
            norm_class_idx: 0
         -
            depth: 6
            value: 2.
            norm_class_idx: 2
         -
            depth: 3
            value: 1.
            norm_class_idx: 1
unsized:
   leaf_shares: !!opencv-matrix
      rows: 31
      cols: 5
      dt: f
      data: [ 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 5.00000000e-01, 0.,
          5.00000000e-01, 0., 0., 0., 0., 0., 0., 1., 0., 0., 0., 0., 0.,
          0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
          0., 0., 0., 0., 0., 0., 1., 0., 0., 0., 0., 0., 0., 0., 1., 0.,
          0., 0., 0., 0., 0., 1., 0., 0., 0., 0., 0., 0., 0., 0., 1., 0.,
          0., 0., 0., 0., 0., 0., 0., 0., 0., 1., 0., 0., 1., 0., 0., 0.,
          0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
          0., 0., 0., 1., 0., 0., 0., 1., 0., 0., 0., 0., 0., 0., 1., 0.,
          0., 0., 0., 0., 1., 0., 0., 0., 0., 0., 0., 1., 0., 0., 0., 0.,
          0., 0., 0., 0., 1., 0., 0., 0., 0., 0., 0., 1., 0., 0., 0., 0.,
          1., 0. ]
   tree:
      format: 3
      is_classifier: 1
      var_all: 15
      var_count: 14
      ord_var_count: 14
      cat_var_count: 1
      training_params:
         use_surrogates: 0
         max_categories: 5
         regression_accuracy: 9.9999997764825821e-03
         max_depth: 8
         min_sample_count: 4
         cross_validation_folds: 0
      global_var_idx: 1
      var_idx: [ 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13 ]
      var_type: [ 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1 ]
      cat_ofs: [ 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
          0, 0, 0, 0, 0, 0, 0, 0, 0 ]
      class_labels: [ 0, 1, 2, 3, 4 ]
      missing_subst: [ 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
          0., 0., 0. ]
      nodes:
         -
            depth: 0
            value: 0.
            norm_class_idx: 0
            splits:
               - { var:11, quality:8.5042381286621094e+01,
                   le:3.2093566656112671e-01 }
         -
            depth: 1
            value: 4.
            norm_class_idx: 4
            splits:
               - { var:6, quality:45., le:3.9431612491607666e+00 }
         -
            depth: 2
            value: 0.
            norm_class_idx: 0
         -
            depth: 2
            value: 4.
            norm_class_idx: 4
         -
            depth: 1
            value: 0.
            norm_class_idx: 0
            splits:
               - { var:12, quality:8.1198348999023438e+01,
                   le:1.2778693437576294e-01 }
         -
            depth: 2
            value: 0.
            norm_class_idx: 0
            splits:
               - { var:10, quality:6.7165809631347656e+01,
                   le:3.4270516037940979e-01 }
         -
            depth: 3
            value: 0.
            norm_class_idx: 0
            splits:
               - { var:1, quality:6.1032691955566406e+01,
                   le:4.9586310982704163e-01 }
         -
            depth: 4
            value: 0.
            norm_class_idx: 0
            splits:
               - { var:13, quality:5.4650943756103516e+01,
                   le:1.5584270656108856e-01 }
         -
            depth: 5
            value: 0.
            norm_class_idx: 0
            splits:
               - { var:6, quality:5.1038459777832031e+01,
                   le:1.1331303119659424e+00 }
         -
            depth: 6
            value: 2.
            norm_class_idx: 2
         -
            depth: 6
            value: 0.
            norm_class_idx: 0
            splits:
               - { var:11, quality:52., le:5.4816496372222900e-01 }
         -
            depth: 7
            value: 0.
            norm_class_idx: 0
         -
            depth: 7
            value: 2.
            norm_class_idx: 2
         -
            depth: 5
            value: 1.
            norm_class_idx: 1
            splits:
               - { var:1, quality:1.0399999618530273e+01,
                   le:3.0930504202842712e-01 }
         -
            depth: 6
            value: 1.
            norm_class_idx: 1
         -
            depth: 6
            value: 2.
            norm_class_idx: 2
            splits:
               - { var:0, quality:5., le:2.9805070161819458e-01 }
         -
            depth: 7
            value: 2.
            norm_class_idx: 2
         -
            depth: 7
            value: 0.
            norm_class_idx: 0
         -
            depth: 4
            value: 2.
            norm_class_idx: 2
            splits:
               - { var:0, quality:2.6500000000000000e+01,
                   le:5.3089225292205811e-01 }
         -
            depth: 5
            value: 2.
            norm_class_idx: 2
            splits:
               - { var:2, quality:2.2086956024169922e+01,
                   le:4.6942067146301270e-01 }
         -
            depth: 6
            value: 2.
            norm_class_idx: 2
            splits:
               - { var:6, quality:23., le:1.6198377609252930e+00 }
         -
            depth: 7
            value: 3.
            norm_class_idx: 3
         -
            depth: 7
            value: 2.
            norm_class_idx: 2
         -
            depth: 6
            value: 4.
            norm_class_idx: 4
         -
            depth: 5
            value: 0.
            norm_class_idx: 0
            splits:
               - { var:4, quality:8., le:1.4199021458625793e-01 }
         -
            depth: 6
            value: 0.
            norm_class_idx: 0
         -
            depth: 6
            value: 2.
            norm_class_idx: 2
         -
            depth: 3
            value: 1.
            norm_class_idx: 1
            splits:
               - { var:10, quality:24., le:3.9392364025115967e-01 }
         -
            depth: 4
            value: 1.
            norm_class_idx: 1
         -
            depth: 4
            value: 3.
            norm_class_idx: 3
         -
            depth: 2
            value: 3.
            norm_class_idx: 3
