# Tutorial regression checks (see tests/regression/README.md).
