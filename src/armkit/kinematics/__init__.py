"""Kinematics: forward (numeric, batched, symbolic), Jacobian, inverse (closed form and numeric)."""
