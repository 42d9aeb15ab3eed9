# What every widget shares: QImage conversion, the dark theme, headline type, the display of
# engine texts, false colours, the frame-rate meter and typed settings entries.
vigil_add_library(vigil_widgets_common
  SOURCES
    include/vigil/widgets/common/settings_entry.h
    include/vigil/widgets/common/dark_theme.h dark_theme.cpp
    include/vigil/widgets/common/headline_label.h headline_label.cpp
    include/vigil/widgets/common/shown_text.h shown_text.cpp
    include/vigil/widgets/common/false_colour.h false_colour.cpp
    include/vigil/widgets/common/frame_rate_meter.h frame_rate_meter.cpp
    include/vigil/widgets/common/image_conversion.h image_conversion.cpp
  PUBLIC_DEPS Qt6::Widgets opencv_core
  PRIVATE_DEPS vigil_engine_core)
set_target_properties(vigil_widgets_common PROPERTIES AUTOMOC ON)
