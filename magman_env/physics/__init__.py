"""Physics of the MagMan platform: constants and the vectorised coil model (model.md 1-3)."""
