wbtune_add_module(control
  SOURCES task.cpp axis_subset_task.cpp position_task.cpp orientation_task.cpp com_task.cpp posture_task.cpp
          friction_cone.cpp sole_contact.cpp zero_skipping_products.cpp whole_body_formulation.cpp whole_body_controller.cpp
         
  DEPS wbtune_model wbtune_qp Eigen3::Eigen)
