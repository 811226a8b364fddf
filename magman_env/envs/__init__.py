"""One small class per registered task."""
