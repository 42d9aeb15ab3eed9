# tests of widgets
