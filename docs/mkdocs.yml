site_name: robolang
site_description: AL and AML robot programming on real kinematics
docs_dir: pages
site_dir: site
strict: true
theme:
  name: mkdocs
  highlightjs: false   # code is highlighted by Pygments (codehilite), which knows AL and AML
extra_css:
  - css/pygments.css
nav:
  - Home: index.md
  - Spatial math: spatial-math.md
  - Robot library: robots.md
  - Inverse kinematics: inverse-kinematics.md
  - Units: units.md
  - AL language: al-language.md
  - AL diagnostics: al-diagnostics.md
  - AML language: aml-language.md
  - Running programs: execution.md
  - Simulation: simulation.md
  - Recordings and pictures: recordings.md
  - REPL and teaching: repl.md
  - World modelling (GDP): world-modelling.md
  - Task-level programming: task-level.md
  - Reproducibility: reproducibility.md
  - Sweeps: sweeps.md
  - Editors (language server): editors.md
  - Performance: performance.md
  - Command line: cli.md
  - Architecture: architecture.md
  - Fuzzing: fuzzing.md
markdown_extensions:
  - toc:
      permalink: true
  - tables
  - fenced_code
  - codehilite:
      guess_lang: false
  - admonition
validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
