format: jb-book
root: book/intro
parts:
  - caption: Getting started
    chapters:
      - file: book/how-to-use
      - file: book/notation
  - caption: Chapters
    chapters:
      - file: notebooks/01-single-node-model
  - caption: Back matter
    chapters:
      - file: book/errata
      - file: book/references
