; BakeBot motion-level domain (paper 4.4.1-4.4.3).
; STRIPS with types, no negative preconditions: pyperplan solves it.
; The contract with the robot (what it reports, what each operator does) is the
; docstring of bakebot/plan/vocabulary.py.
(define (domain bakebot-kitchen)
  (:requirements :strips :typing)
  (:types
    arm pos bowl spatula oven location vessel - object
    mixer pan - vessel)

  (:predicates
    ; the robot
    (base-at ?l - location)
    (arm-free ?a - arm)
    (holding ?a - arm ?b - bowl ?p - pos)
    (holding-rim ?a - arm ?m - mixer)
    (holding-spatula ?a - arm ?s - spatula)
    (holding-pan ?a - arm ?p - pan)
    (objects-detected)
    ; static facts about places and grasps
    (is-table ?l - location)
    (faces-oven ?l - location ?o - oven)
    (reachable ?b - bowl ?p - pos)
    ; ingredient bowls
    (on-table ?b - bowl)
    (lifted ?b - bowl)
    (over-mixing-bowl ?b - bowl ?m - mixer)
    (tipped ?b - bowl)
    (poured ?b - bowl)
    (discarded ?b - bowl)
    ; mixing bowl, pan, spatula
    (empty ?v - vessel)
    (nonempty ?v - vessel)
    (mixing-bowl-on-table ?m - mixer)
    (over-pan ?m - mixer ?p - pan)
    (mixing-bowl-tipped ?m - mixer)
    (spatula-on-table ?s - spatula)
    (spatula-free ?s - spatula)
    (spatula-in ?s - spatula ?m - mixer)
    (pan-on-table ?p - pan)
    (pan-in-oven ?p - pan ?o - oven)
    (greased ?p - pan)
    ; the oven
    (door-closed ?o - oven)
    (door-open ?o - oven)
    (handle-located ?o - oven)
    (oven-hot ?o - oven)
    ; outcomes: true only inside the baking primitive that made them
    (mixed ?m - mixer)
    (oven-set ?o - oven)
    (baked ?p - pan)
    (waited))

  ; ---- 4.4.1 detecting and pouring ingredients ----
  (:action detect-objects
    :parameters (?l - location)
    :precondition (and (base-at ?l) (is-table ?l))
    :effect (objects-detected))

  (:action grasp-bowl
    :parameters (?a - arm ?b - bowl ?p - pos ?l - location)
    :precondition (and (arm-free ?a) (on-table ?b) (reachable ?b ?p) (objects-detected)
                       (base-at ?l) (is-table ?l))
    :effect (and (holding ?a ?b ?p) (not (arm-free ?a))))

  (:action lift-bowl
    :parameters (?a - arm ?b - bowl ?p - pos)
    :precondition (and (holding ?a ?b ?p) (on-table ?b))
    :effect (and (lifted ?b) (not (on-table ?b))))

  (:action move-upright
    :parameters (?a - arm ?b - bowl ?p - pos ?m - mixer)
    :precondition (and (holding ?a ?b ?p) (lifted ?b) (mixing-bowl-on-table ?m))
    :effect (and (over-mixing-bowl ?b ?m) (not (lifted ?b))))

  (:action pour-bowl
    :parameters (?a - arm ?b - bowl ?p - pos ?m - mixer)
    :precondition (and (holding ?a ?b ?p) (over-mixing-bowl ?b ?m))
    :effect (and (tipped ?b) (nonempty ?m) (not (empty ?m))))

  (:action shake-bowl
    :parameters (?a - arm ?b - bowl ?p - pos)
    :precondition (and (holding ?a ?b ?p) (tipped ?b))
    :effect (and (poured ?b) (not (tipped ?b))))

  (:action discard-bowl
    :parameters (?a - arm ?b - bowl ?p - pos ?m - mixer)
    :precondition (and (holding ?a ?b ?p) (poured ?b) (over-mixing-bowl ?b ?m))
    :effect (and (discarded ?b) (arm-free ?a)
                 (not (holding ?a ?b ?p)) (not (over-mixing-bowl ?b ?m))))

  ; ---- 4.4.2 mixing and scraping ----
  (:action grasp-rim
    :parameters (?a - arm ?m - mixer)
    :precondition (and (arm-free ?a) (mixing-bowl-on-table ?m) (objects-detected))
    :effect (and (holding-rim ?a ?m) (not (arm-free ?a))))

  (:action release-rim
    :parameters (?a - arm ?m - mixer)
    :precondition (and (holding-rim ?a ?m) (mixing-bowl-on-table ?m))
    :effect (and (arm-free ?a) (not (holding-rim ?a ?m))))

  (:action grasp-spatula
    :parameters (?a - arm ?s - spatula)
    :precondition (and (arm-free ?a) (spatula-on-table ?s) (objects-detected))
    :effect (and (holding-spatula ?a ?s) (not (arm-free ?a)) (not (spatula-on-table ?s))))

  (:action put-down-spatula
    :parameters (?a - arm ?s - spatula)
    :precondition (and (holding-spatula ?a ?s) (spatula-free ?s))
    :effect (and (spatula-on-table ?s) (arm-free ?a) (not (holding-spatula ?a ?s))))

  (:action plunge-spatula
    :parameters (?a - arm ?s - spatula ?h - arm ?m - mixer)
    :precondition (and (holding-spatula ?a ?s) (spatula-free ?s) (holding-rim ?h ?m) (nonempty ?m))
    :effect (and (spatula-in ?s ?m) (not (spatula-free ?s))))

  (:action mix-batter
    :parameters (?a - arm ?s - spatula ?h - arm ?m - mixer)
    :precondition (and (holding-spatula ?a ?s) (spatula-in ?s ?m) (holding-rim ?h ?m)
                       (mixing-bowl-on-table ?m))
    :effect (mixed ?m))

  (:action wipe-spatula
    :parameters (?a - arm ?s - spatula ?m - mixer)
    :precondition (and (holding-spatula ?a ?s) (spatula-in ?s ?m))
    :effect (and (spatula-free ?s) (not (spatula-in ?s ?m))))

  (:action lift-over-pan
    :parameters (?a - arm ?m - mixer ?p - pan)
    :precondition (and (holding-rim ?a ?m) (mixing-bowl-on-table ?m) (pan-on-table ?p))
    :effect (and (over-pan ?m ?p) (not (mixing-bowl-on-table ?m))))

  (:action pour-batter
    :parameters (?a - arm ?m - mixer ?p - pan)
    :precondition (and (holding-rim ?a ?m) (over-pan ?m ?p) (nonempty ?m))
    :effect (and (mixing-bowl-tipped ?m) (nonempty ?p) (not (empty ?p))))

  (:action scrape-bowl
    :parameters (?a - arm ?s - spatula ?h - arm ?m - mixer ?p - pan)
    :precondition (and (holding-spatula ?a ?s) (spatula-in ?s ?m) (holding-rim ?h ?m)
                       (over-pan ?m ?p) (mixing-bowl-tipped ?m))
    :effect (and (empty ?m) (not (nonempty ?m)) (not (mixing-bowl-tipped ?m))))

  (:action lower-mixing-bowl
    :parameters (?a - arm ?m - mixer ?p - pan)
    :precondition (and (holding-rim ?a ?m) (over-pan ?m ?p))
    :effect (and (mixing-bowl-on-table ?m) (not (over-pan ?m ?p)) (not (mixing-bowl-tipped ?m))))

  ; ---- 4.4.3 oven operation ----
  (:action drive
    :parameters (?from - location ?to - location ?o - oven)
    :precondition (base-at ?from)
    :effect (and (base-at ?to) (not (base-at ?from))
                 (not (objects-detected)) (not (handle-located ?o))))

  (:action locate-handle
    :parameters (?o - oven ?l - location)
    :precondition (and (base-at ?l) (faces-oven ?l ?o))
    :effect (handle-located ?o))

  (:action open-door
    :parameters (?a - arm ?o - oven ?l - location)
    :precondition (and (arm-free ?a) (handle-located ?o) (door-closed ?o) (base-at ?l) (faces-oven ?l ?o))
    :effect (and (door-open ?o) (not (door-closed ?o))))

  (:action close-door
    :parameters (?a - arm ?o - oven ?l - location)
    :precondition (and (arm-free ?a) (door-open ?o) (base-at ?l) (faces-oven ?l ?o))
    :effect (and (door-closed ?o) (not (door-open ?o))))

  ; the pan leaves the table only for an open oven, as in the paper's order
  (:action grasp-pan
    :parameters (?a - arm ?p - pan ?l - location ?o - oven)
    :precondition (and (arm-free ?a) (pan-on-table ?p) (base-at ?l) (is-table ?l) (door-open ?o))
    :effect (and (holding-pan ?a ?p) (not (arm-free ?a)) (not (pan-on-table ?p))))

  (:action insert-pan
    :parameters (?a - arm ?p - pan ?o - oven ?l - location)
    :precondition (and (holding-pan ?a ?p) (door-open ?o) (base-at ?l) (faces-oven ?l ?o))
    :effect (and (pan-in-oven ?p ?o) (arm-free ?a) (not (holding-pan ?a ?p))))

  (:action remove-pan
    :parameters (?a - arm ?p - pan ?o - oven ?l - location)
    :precondition (and (arm-free ?a) (pan-in-oven ?p ?o) (door-open ?o) (base-at ?l) (faces-oven ?l ?o))
    :effect (and (holding-pan ?a ?p) (not (arm-free ?a)) (not (pan-in-oven ?p ?o))))

  ; the oven is closed again before the pan is put down, as in the paper's order
  (:action place-pan
    :parameters (?a - arm ?p - pan ?l - location ?o - oven)
    :precondition (and (holding-pan ?a ?p) (base-at ?l) (is-table ?l) (door-closed ?o))
    :effect (and (pan-on-table ?p) (arm-free ?a) (not (holding-pan ?a ?p))))

  (:action set-oven
    :parameters (?o - oven ?l - location)
    :precondition (and (base-at ?l) (faces-oven ?l ?o) (door-closed ?o))
    :effect (and (oven-hot ?o) (oven-set ?o)))

  (:action bake-pan
    :parameters (?p - pan ?o - oven)
    :precondition (and (pan-in-oven ?p ?o) (door-closed ?o) (oven-hot ?o))
    :effect (baked ?p))

  ; ---- extended primitives ----
  (:action grease-pan
    :parameters (?a - arm ?p - pan ?l - location)
    :precondition (and (arm-free ?a) (pan-on-table ?p) (empty ?p) (base-at ?l) (is-table ?l))
    :effect (greased ?p))

  (:action wait
    :parameters (?l - location)
    :precondition (base-at ?l)
    :effect (waited))
)
