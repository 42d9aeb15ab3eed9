# translations are compiled into the vigil executable by app/gui/CMakeLists.txt (qt_add_translations)
