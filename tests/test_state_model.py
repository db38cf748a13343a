"""The crossing-state model: notation, renumbering, identity (docs/model.md sections 1-2)."""

import pytest

from knotasp import KnotaspInputError, parse, parse_state
from knotasp.model.planarity import faces, infer_layers, is_realizable, layer_assignments

OVERHAND = "E_l-C1+a-C2+b-C3+a-C1+b-C2+a-C3+b-E_r"
FIG2 = "E_l-C1+-C2+-C3--C4--C5+-C1+-C2+-C5+-C4--C3--E_r"


def test_parse_and_print_round_trip():
    s = parse_state(OVERHAND)
    assert s.n == 3
    assert s.notation() == OVERHAND


def test_separators_spaces_and_dashes_mix():
    assert parse_state("E_l C1+a C2+b C3+a C1+b C2+a C3+b E_r") == parse_state(OVERHAND)
    assert parse_state("E_l - C1+a -C1+b- E_r").notation() == "E_l-C1+a-C1+b-E_r"


def test_minus_type_next_to_dash_separator():
    s = parse_state("E_l-C1--C1--E_r")
    assert [p.sign for p in s.passages] == ["-", "-"]


def test_renumbering_by_first_appearance():
    s = parse_state("E_l-C7+a-C3+b-C5+a-C7+b-C3+a-C5+b-E_r")
    assert s.notation() == OVERHAND


def test_segments_have_the_papers_names():
    assert parse_state(OVERHAND).segments() == [
        "L_{l,1a}", "L_{1a,2b}", "L_{2b,3a}", "L_{3a,1b}", "L_{1b,2a}", "L_{2a,3b}", "L_{3b,r}"]


def test_identity_up_to_renumbering_and_flip():
    a = parse_state(OVERHAND)
    renamed = parse_state("E_l-C2+a-C9+b-C4+a-C2+b-C9+a-C4+b-E_r")
    flipped = parse_state("E_l-C1+b-C2+a-C3+b-C1+a-C2+b-C3+a-E_r")
    assert a.key() == renamed.key() == flipped.key()
    assert a.canonical().notation() == flipped.canonical().notation()
    assert {a.key(): 1}[flipped.key()] == 1  # usable as a dict key
    # the flip decides identity only: the state keeps its orientation
    assert flipped.notation() == "E_l-C1+b-C2+a-C3+b-C1+a-C2+b-C3+a-E_r"


def test_mirror_is_a_different_state():
    assert parse_state(OVERHAND).key() != parse_state(OVERHAND.replace("+", "-")).key()


def test_overhand_is_realizable_with_n_plus_1_faces():
    s = parse_state(OVERHAND)
    assert is_realizable(s)
    assert len(faces(s)) == s.n + 1


def test_overhand_with_types_pp_minus_and_alternating_layers_is_not_realizable():
    s = parse_state("E_l-C1+a-C2+b-C3-a-C1+b-C2+a-C3-b-E_r")
    assert not is_realizable(s)
    with pytest.raises(KnotaspInputError) as e:
        infer_layers(s)
    assert e.value.kind == "not-realizable"


def test_fig2_has_exactly_two_realizable_assignments_one_state():
    s = parse_state(FIG2)
    good = [x for x in layer_assignments(s) if is_realizable(x)]
    assert len(good) == 2
    assert good[0].key() == good[1].key()
    assert good[0].flipped() == good[1]


def test_inferred_layers_keep_the_first_crossing_above():
    assert parse("E_l-C1+-C2+-C3+-C1+-C2+-C3+-E_r").notation() == OVERHAND


def test_two_kinks_without_layers_are_ambiguous():
    with pytest.raises(KnotaspInputError) as e:
        parse("E_l-C1+-C1+-C2+-C2+-E_r")
    assert e.value.kind == "ambiguous-layers"
    assert "Candidates" in str(e.value)


def test_partial_layers_are_completed():
    # one layer given fixes the orientation of the pair
    assert parse("E_l-C1+b-C2+-C3+-C1+-C2+-C3+-E_r").notation() == \
        "E_l-C1+b-C2+a-C3+b-C1+a-C2+b-C3+a-E_r"


@pytest.mark.parametrize("text,kind,token", [
    ("E_l-C1+a-E_r", "crossing-count", "C1"),
    ("E_l-C1+a-C1+b-C1+a-E_r", "crossing-count", "C1"),
    ("E_l-C1+a-C1+a-E_r", "layer-twice", "C1"),
    ("E_l-C1+a-C1-b-E_r", "sign-mismatch", "C1"),
    ("E_l-C1+a-X2-C1+b-E_r", "bad-token", "X2"),
    ("E_l-C1a-C1b-E_r", "bad-token", "C1a"),
    ("C1+a-C1+b-E_r", "bad-ends", "C1+a"),
    ("E_l-C1+a-C1+b", "bad-ends", "C1+b"),
])
def test_notation_errors_name_the_token(text, kind, token):
    with pytest.raises(KnotaspInputError) as e:
        parse_state(text)
    assert e.value.kind == kind
    assert e.value.token == token
    assert token in str(e.value)
