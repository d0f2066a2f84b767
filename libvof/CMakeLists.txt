# Populated by its own issue (see docs/ROADMAP.md); nothing is built here yet.
