site_name: rr4rr_pin
site_description: Dynamics, elastic balancing and natural motion of the RR-4R-R robot, on Pinocchio
docs_dir: docs
strict: true
nav:
  - Home: index.md
  - Design: design.md
  - Errata: errata.md
  - "Tutorial: your own robot, end to end": tutorial.md
  - "Any closed chain": chains.md
  - API reference:
      - api/index.md
      - core: api/core.md
      - chain: api/chain.md
      - robot: api/robot.md
      - balancing: api/balancing.md
      - tasks: api/tasks.md
      - maps: api/maps.md
      - design: api/design.md
      - drives: api/drives.md
      - scara: api/scara.md
      - paper: api/paper.md
      - app: api/app.md
theme:
  name: readthedocs
plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          options:
            docstring_style: google
            show_source: false
            show_root_heading: false
            members_order: source
            filters: ["!^_"]
            heading_level: 3
markdown_extensions:
  - admonition
  - tables
