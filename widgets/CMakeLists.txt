# Qt widgets: see widgets/README
