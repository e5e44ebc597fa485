# Default study (for now the demonstration elastic impact; the drop-weight study replaces it).
# Every key is described in workflow/schemas/config.schema.yaml.
cases:
  bar_on_wall: config/cases/bar_on_wall.yaml
spacings: [5.0e-3, 2.5e-3]
materials_file: config/materials.yaml
