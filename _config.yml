# Jupyter Book 1.x configuration for the rpr3-gauss companion book.
# Built with `make book`; chapter sources live under book/, the toc is _toc.yml.

title: "The 3-RPR forward position problem in the Gauss plane"
author: "rpr3-gauss authors"
copyright: "2026"
logo: ""

# Only the files listed in _toc.yml are read; everything else in the repo
# (the virtualenv above all) is kept away from Sphinx.
only_build_toc_files: true
exclude_patterns:
  - .venv
  - .venv/**
  - .bench-venv
  - .bench-venv/**
  - .lowest-venv
  - .lowest-venv/**
  - _build
  - _build/**
  - tests
  - tests/**
  - benchmarks
  - benchmarks/**
  - .ci
  - .ci/**
  - .git
  - .pytest_cache
  - .hypothesis
  - "**/__pycache__"
  - "**.ipynb_checkpoints"
  - "*.egg-info"
  - rpr3
  - README.md
  - requirements.txt
  - pyproject.toml
  - Makefile

execute:
  execute_notebooks: force
  allow_errors: false
  raise_on_error: true
  timeout: 300
  run_in_temp: false
  stderr_output: show

parse:
  myst_enable_extensions:
    - amsmath
    - colon_fence
    - dollarmath
    - deflist
    - substitution

bibtex_bibfiles:
  - book/references.bib

html:
  use_edit_page_button: false
  use_repository_button: false
  use_issues_button: false
  use_multitoc_numbering: true
  home_page_in_navbar: true
  extra_footer: ""
  baseurl: ""

launch_buttons:
  notebook_interface: classic
  binderhub_url: ""
  jupyterhub_url: ""
  thebe: false
  colab_url: ""
  deepnote_url: ""

repository:
  url: ""
  path_to_book: ""
  branch: main

latex:
  latex_engine: xelatex

sphinx:
  # NOTE: `extra_extensions` is NOT used. Jupyter Book appends extras to its
  # default list, and that list contains sphinx_thebe (which writes a CDN URL
  # for thebe into every page). The complete list is set
  # instead under `config: extensions:` below, which replaces Jupyter Book's
  # list. Add new extensions there.
  recursive_update: false
  # Puts book/_ext on sys.path for the `buildinfo` extension listed below.
  local_extensions:
    buildinfo: book/_ext
  config:
    extensions:
      # Jupyter Book's defaults, minus sphinx_thebe and sphinx.ext.intersphinx
      # (no network, nothing to link to). sphinx_comments stays because Jupyter
      # Book always sets comments_config; with comments off it adds nothing.
      - sphinx_togglebutton
      - sphinx_copybutton
      - sphinx_comments
      - myst_nb
      - jupyter_book
      - sphinx_external_toc
      - sphinx_design
      - sphinx_book_theme
      # bibtex_bibfiles above would add this one; the list here replaces it.
      - sphinxcontrib.bibtex
      # Project extras.
      - sphinx_proof
      - sphinx.ext.autodoc
      - sphinx.ext.napoleon
      # MathJax 3 shipped inside the sphinx-mathjax-offline wheel (its import
      # name has dashes); it copies MathJax to _build/html/_static/mathjax at
      # the end of the build and points mathjax_path there.
      - sphinx-mathjax-offline
      # Build facts and data downloads for book/reproducibility.md (book/_ext,
      # build tooling that does not ship in the package).
      - buildinfo
    numfig: true
    nitpicky: true
    # myst-nb would otherwise inject require.js and the widget manager from a CDN.
    nb_ipywidgets_js: {}
    # stdout may reach the page as several blocks; one block per cell reads better.
    nb_merge_streams: true
    # Markdown that cells display (tables, math) is parsed as MyST, as the chapters write it.
    nb_render_markdown_format: myst
    mathjax_path: mathjax/tex-chtml.js
    # The book's own static files: layout CSS and the offline explorer.
    html_static_path: ["book/_static"]
    html_css_files: ["rpr3-book.css"]
    html_js_files: ["rpr3-book.js"]
    autodoc_member_order: bysource
    autodoc_typehints: signature
    # Readable signatures: defaults as written in the source (no
    # `<function ...>` reprs), and constants without their (long) values.
    autodoc_preserve_defaults: true
    autodoc_default_options:
      no-value: true
    napoleon_numpy_docstring: true
    napoleon_google_docstring: false
    # NumPy-style "x : three positive rationals" types are prose, not class
    # names: render them as text instead of cross-references (which -n would
    # report as missing targets).
    napoleon_use_param: false
    napoleon_use_rtype: false
    # There is no network, so no intersphinx inventories: references to
    # third-party objects (mostly from type hints) cannot resolve. Ignore
    # those, and only those; references into rpr3 must resolve.
    nitpick_ignore_regex:
      - ["py:.*", "(sympy|mpmath|numpy|np|flint|matplotlib|fractions|decimal|typing|collections|pathlib|argparse|json|os|importlib|contextlib)(\\..*)?"]
      - ["py:.*", "(Poly|Expr|Symbol|Rational|GroebnerBasis|Fraction|Path|Sequence|Iterable|Mapping|ndarray|mpc|mpf)"]
      - ["py:.*", "(fmpq|fmpz|fmpq_poly|fmpz_poly|acb|arb|acb_poly|fmpz_mpoly|fmpq_mpoly|fmpz_mpoly_ctx|Figure|Axes|BinaryIO|Any|Callable)"]
      # Names in annotations that autodoc leaves unqualified (postponed evaluation);
      # their qualified references elsewhere in the docs do resolve.
      - ["py:class", "(QI|GaussPoly|ShapeData|CertifiedRoot|rpr3\\.plot\\.style\\._F|rpr3\\.cli\\.common\\._T)"]
