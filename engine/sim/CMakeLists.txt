# engine/sim: one episode (body + muscles + controller + recorder + metrics).
include(fitness.cmake OPTIONAL)
