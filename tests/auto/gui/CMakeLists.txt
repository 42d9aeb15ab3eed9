# tests of gui
