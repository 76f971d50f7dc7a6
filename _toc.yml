format: jb-book
root: book/intro
parts:
  - caption: Back matter
    chapters:
      - file: book/errata
      - file: book/references
