from dialoguestl.stl import Param, bind, parameters, parse, robustness


def test_parameters_in_order_of_appearance():
    formula = parse("F[0,tau1](robotAt(x,y) & F[0,tau2] lampOn)", parameters={"x", "y"})
    assert [p.name for p in parameters(formula)] == ["tau1", "x", "y", "tau2"]


def test_bind_fills_named_parameters_only():
    formula = parse("F[0,tau1](robotAt(x,y) & F[0,tau2] lampOn)", parameters={"x", "y"})
    partial = bind(formula, {"tau1": 10, "x": 7, "y": 4})
    assert str(partial) == "F[0,10](robotAt(7,4) & F[0,tau2](lampOn))"
    assert parameters(partial) == [Param("tau2")]
    full = bind(partial, {"tau2": 3})
    assert parameters(full) == []
    signals = {"robotAt(7,4)": [-2, -1, 0, 0], "lampOn": [-1, -1, -1, 2]}
    assert robustness(full, signals)[0] == 0.0
