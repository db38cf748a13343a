# A lesson's exercises for knotasp serve --exercises docs/examples/exercises.yaml
# (docs/classroom.md, "Exercises").
exercises:
  - task: overhand
    ops: raveling,arranging
    hint: the end that is free can be drawn back through the crossing it last passed
  - name: three crossings
    initial: E_l-C1-b-C1-a-C2-a-C3+a-C3+b-C2-b-E_r
    goal: E_l-E_r
    ops: raveling
    hint: a loop whose two ends cross can be pulled out, and so can the loop inside a loop
  - task: fig2
    hint: look for a bigon, two segments that bound one face
  - name: tie a loop
    initial: E_l-E_r
    goal: E_l-C1+a-C1+b-E_r
    ops: crossing
    fixed: [left]
    manipulators: 2
    hint: a loop is a segment crossed by itself
