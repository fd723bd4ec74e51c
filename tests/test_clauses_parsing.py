from rosgpt_local import compile_ontology, load_ontology
from rosgpt_local.clauses import split_clauses, text_quantities
from rosgpt_local.parsing import parse_reply


def test_split_clauses_keeps_decimals():
    assert split_clauses("Move 2.4 meters, then turn right and go home.") == ["Move 2.4 meters", "turn right", "go home"]


def test_text_quantities_longest_match_wins():
    q = text_quantities("Rotate 60 degree at 10 degrees per second")
    assert q == {("angle", 60.0), ("angular_speed", 10.0)}


def test_parse_reply_classes():
    c = compile_ontology(load_ontology())
    ok = '[{"action":"go_to_goal","place":"kitchen"}]'
    assert parse_reply("Sure! " + ok + " done", c).status == "valid"
    assert parse_reply("I cannot do that", c).status == "invalid_json"
    assert parse_reply('[{"action":"take_picture"}]', c).status == "invented_action"
    bad = parse_reply('[{"action":"go_to_goal","place":"garage"}]', c)
    assert bad.status == "schema_violation" and "place" in bad.error
    wire = '{"action":"go_to_goal","params":{"location":{"type":"str","value":"kitchen"}}}'
    r = parse_reply(wire, c)
    assert r.status == "valid" and r.format == "wire"
