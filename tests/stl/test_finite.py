from dialoguestl.stl import finite_reading, parse, robustness, satisfies


def test_a_later_bounded_always_must_last_its_window():
    stay = parse("F[0,20](G[0,3](sit))")
    sits_and_stops = {"sit": [-1, 1]}
    sits_and_stays = {"sit": [-1, 1, 1, 1, 1]}
    assert satisfies(stay, sits_and_stops)  # RTAMT's clipped window: the reading for everything else
    assert not satisfies(finite_reading(stay), sits_and_stops)
    assert satisfies(finite_reading(stay), sits_and_stays)
    assert not satisfies(finite_reading(stay), {"sit": [-1, 1, 1, 1]})  # one second short


def test_an_invariant_over_the_whole_task_keeps_the_clipped_reading():
    for text in ("G[0,1000](!water)", "G[0,1000](!water) & F[0,5](key)", "G[0,100](door -> !lamp)",
                 "F[0,5](!G[0,3](a))", "F[0,5](G[0,inf](a))"):
        formula = parse(text)
        assert finite_reading(formula) == formula, text


def test_where_the_window_fits_the_robustness_is_rtamts():
    stay = parse("F[0,10](G[0,2](a))")
    signals = {"a": [-2.0, 0.5, 3.0, 2.0, 1.0, 0.25, -1.0]}
    assert list(robustness(finite_reading(stay), signals))[:3] == list(robustness(stay, signals))[:3]
    assert str(finite_reading(parse("G[0,9](a -> G[0,2] b)"))) == "G[0,9](a -> G[0,2](b) & F[2,2](true))"
