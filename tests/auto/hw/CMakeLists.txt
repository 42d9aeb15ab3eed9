# tests of hw
