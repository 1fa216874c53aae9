"""Checks of operations: diagnostics and rules."""
