# the workstation
