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
      rows: 23
      cols: 5
      dt: f
      data: [ 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 1.,
          0., 0., 1., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
          0., 0., 1., 0., 0., 0., 1., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
          0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
          0., 0., 0., 0., 0., 0., 0., 1., 0., 0., 0., 0., 0., 0., 0., 1.,
          0., 0., 1., 0., 0., 0., 2.50000000e-01, 0., 0., 0.,
          7.50000000e-01, 0., 0., 0., 0., 0., 1., 0., 0., 0., 0., 0., 0.,
          1., 0., 0., 1., 0., 0., 0., 0., 0., 1., 0., 0., 0. ]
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
               - { var:11, quality:8.3947746276855469e+01,
                   le:3.2232356071472168e-01 }
         -
            depth: 1
            value: 4.
            norm_class_idx: 4
            splits:
               - { var:7, quality:43., le:9.3727266788482666e-01 }
         -
            depth: 2
            value: 4.
            norm_class_idx: 4
         -
            depth: 2
            value: 2.
            norm_class_idx: 2
         -
            depth: 1
            value: 0.
            norm_class_idx: 0
            splits:
               - { var:7, quality:8.1443443298339844e+01,
                   le:2.4993321299552917e-01 }
         -
            depth: 2
            value: 3.
            norm_class_idx: 3
            splits:
               - { var:4, quality:40., le:1.6359104216098785e-01 }
         -
            depth: 3
            value: 3.
            norm_class_idx: 3
         -
            depth: 3
            value: 2.
            norm_class_idx: 2
         -
            depth: 2
            value: 0.
            norm_class_idx: 0
            splits:
               - { var:8, quality:7.4787231445312500e+01,
                   le:1.2055277824401855e+00 }
         -
            depth: 3
            value: 0.
            norm_class_idx: 0
            splits:
               - { var:7, quality:7.2523811340332031e+01,
                   le:1.1174257993698120e+00 }
         -
            depth: 4
            value: 2.
            norm_class_idx: 2
            splits:
               - { var:7, quality:3.1915119171142578e+01,
                   le:7.7648448944091797e-01 }
         -
            depth: 5
            value: 0.
            norm_class_idx: 0
            splits:
               - { var:7, quality:7.0555553436279297e+00,
                   le:5.7536792755126953e-01 }
         -
            depth: 6
            value: 0.
            norm_class_idx: 0
            splits:
               - { var:8, quality:7.2857141494750977e+00,
                   le:2.7382773160934448e-01 }
         -
            depth: 7
            value: 0.
            norm_class_idx: 0
            splits:
               - { var:0, quality:7., le:5.0478553771972656e-01 }
         -
            depth: 8
            value: 0.
            norm_class_idx: 0
         -
            depth: 8
            value: 3.
            norm_class_idx: 3
         -
            depth: 7
            value: 1.
            norm_class_idx: 1
         -
            depth: 6
            value: 4.
            norm_class_idx: 4
         -
            depth: 5
            value: 2.
            norm_class_idx: 2
            splits:
               - { var:4, quality:29., le:-6.7686967551708221e-02 }
         -
            depth: 6
            value: 0.
            norm_class_idx: 0
         -
            depth: 6
            value: 2.
            norm_class_idx: 2
         -
            depth: 4
            value: 0.
            norm_class_idx: 0
         -
            depth: 3
            value: 1.
            norm_class_idx: 1
unsized:
   leaf_shares: !!opencv-matrix
      rows: 27
      cols: 5
      dt: f
      data: [ 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 1., 0., 0.,
          0., 0., 0., 0., 1., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
          0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 1., 0., 0.,
          1., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
          0., 0., 0., 0., 0., 0., 0., 0., 1., 0., 0., 0., 1., 0., 0., 0.,
          0., 0., 0., 5.00000000e-01, 2.50000000e-01, 2.50000000e-01, 1.,
          0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 1., 0., 0., 0., 0.,
          0., 0., 0., 1., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 1., 0.,
          0., 0., 3.33333343e-01, 0., 0., 3.33333343e-01, 3.33333343e-01,
          0., 1., 0., 0., 0., 0., 0., 0., 1., 0. ]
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
               - { var:11, quality:8.3947746276855469e+01,
                   le:3.2232356071472168e-01 }
         -
            depth: 1
            value: 4.
            norm_class_idx: 4
            splits:
               - { var:12, quality:43., le:2.1829802542924881e-02 }
         -
            depth: 2
            value: 2.
            norm_class_idx: 2
         -
            depth: 2
            value: 4.
            norm_class_idx: 4
         -
            depth: 1
            value: 0.
            norm_class_idx: 0
            splits:
               - { var:12, quality:8.1177421569824219e+01,
                   le:1.2769778072834015e-01 }
         -
            depth: 2
            value: 0.
            norm_class_idx: 0
            splits:
               - { var:10, quality:6.6294120788574219e+01,
                   le:3.4195011854171753e-01 }
         -
            depth: 3
            value: 0.
            norm_class_idx: 0
            splits:
               - { var:12, quality:5.6779220581054688e+01,
                   le:3.9886727929115295e-02 }
         -
            depth: 4
            value: 2.
            norm_class_idx: 2
            splits:
               - { var:0, quality:14., le:1.2373170256614685e-01 }
         -
            depth: 5
            value: 4.
            norm_class_idx: 4
         -
            depth: 5
            value: 2.
            norm_class_idx: 2
         -
            depth: 4
            value: 0.
            norm_class_idx: 0
            splits:
               - { var:9, quality:5.9346691131591797e+01,
                   le:4.2060905694961548e-01 }
         -
            depth: 5
            value: 0.
            norm_class_idx: 0
            splits:
               - { var:3, quality:5.3181819915771484e+01,
                   le:2.0082700939383358e-04 }
         -
            depth: 6
            value: 0.
            norm_class_idx: 0
            splits:
               - { var:6, quality:5.6428570747375488e+00,
                   le:1.6530303955078125e+00 }
         -
            depth: 7
            value: 0.
            norm_class_idx: 0
            splits:
               - { var:6, quality:7., le:1.3986821174621582e+00 }
         -
            depth: 8
            value: 1.
            norm_class_idx: 1
         -
            depth: 8
            value: 0.
            norm_class_idx: 0
         -
            depth: 7
            value: 2.
            norm_class_idx: 2
         -
            depth: 6
            value: 0.
            norm_class_idx: 0
         -
            depth: 5
            value: 2.
            norm_class_idx: 2
            splits:
               - { var:11, quality:1.8846153259277344e+01,
                   le:3.3582761883735657e-01 }
         -
            depth: 6
            value: 2.
            norm_class_idx: 2
         -
            depth: 6
            value: 1.
            norm_class_idx: 1
            splits:
               - { var:13, quality:8.3333330154418945e+00,
                   le:1.2926268577575684e-01 }
         -
            depth: 7
            value: 0.
            norm_class_idx: 0
         -
            depth: 7
            value: 1.
            norm_class_idx: 1
            splits:
               - { var:0, quality:7., le:4.9860849976539612e-01 }
         -
            depth: 8
            value: 1.
            norm_class_idx: 1
         -
            depth: 8
            value: 0.
            norm_class_idx: 0
         -
            depth: 3
            value: 1.
            norm_class_idx: 1
         -
            depth: 2
            value: 3.
            norm_class_idx: 3
