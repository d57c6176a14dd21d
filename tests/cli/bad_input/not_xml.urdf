robot: this is YAML, not a URDF
