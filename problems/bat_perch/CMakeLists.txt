coopt_add_problem(bat_perch SOURCES bat_perch.cpp bat_drawing.cpp)
