# expect: :4:40: course.goal: key given twice (first at line 4, column 26)
name: dup
terrain: {min: [-10, -10], max: [10, 10]}
course: {start: [-5, 0], goal: [5, 0], goal: [6, 0]}
