# Who is at the workstation: the login, the first run's demo users, the role routing and
# auto-lock, the admin's user list, the technicians' route to commissioning, and the scripted
# review demo. Wiring only.
vigil_add_library(vigil_gui_login
  SOURCES
    commissioning_route.h commissioning_route.cpp
    demo_users.h demo_users.cpp
    lock_cover.h lock_cover.cpp
    login_window.h login_window.cpp
    review_demo.h review_demo.cpp
    review_scripted.h review_scripted.cpp
    session_controller.h session_controller.cpp
    user_admin_window.h user_admin_window.cpp
  PUBLIC_DEPS vigil_gui vigil_gui_review vigil_gui_commissioning vigil_app_common Qt6::Widgets Qt6::Concurrent)
set_target_properties(vigil_gui_login PROPERTIES AUTOMOC ON)
target_include_directories(vigil_gui_login PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
