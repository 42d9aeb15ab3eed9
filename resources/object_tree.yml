%YAML:1.0
---
format: vigil-object-tree-1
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
leaf_shares: !!opencv-matrix
   rows: 11
   cols: 5
   dt: f
   data: [ 0., 0., 0., 0., 0., 0., 0., 0., 0., 1., 0., 0., 0., 0., 0.,
       0., 0., 0., 1., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
       0., 0., 1., 0., 1., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
       0., 1., 0., 0., 0., 0., 0., 1. ]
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
   cat_ofs: [ 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0 ]
   class_labels: [ 0, 3, 4 ]
   missing_subst: [ 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
       0., 0. ]
   nodes:
      -
         depth: 0
         value: 4.
         norm_class_idx: 2
         splits:
            - { var:11, quality:1.5555555725097656e+02,
                le:3.2533931732177734e-01 }
      -
         depth: 1
         value: 4.
         norm_class_idx: 2
      -
         depth: 1
         value: 3.
         norm_class_idx: 1
         splits:
            - { var:2, quality:1.2941175842285156e+02,
                le:4.8117447644472122e-02 }
      -
         depth: 2
         value: 3.
         norm_class_idx: 1
      -
         depth: 2
         value: 0.
         norm_class_idx: 0
         splits:
            - { var:11, quality:6.1462364196777344e+01,
                le:3.5786983370780945e-01 }
      -
         depth: 3
         value: 0.
         norm_class_idx: 0
         splits:
            - { var:6, quality:62., le:1.0340011119842529e+00 }
      -
         depth: 4
         value: 3.
         norm_class_idx: 1
      -
         depth: 4
         value: 0.
         norm_class_idx: 0
      -
         depth: 3
         value: 4.
         norm_class_idx: 2
         splits:
            - { var:6, quality:6., le:1.9214285612106323e+00 }
      -
         depth: 4
         value: 3.
         norm_class_idx: 1
      -
         depth: 4
         value: 4.
         norm_class_idx: 2
