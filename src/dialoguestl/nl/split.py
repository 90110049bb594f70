"""Stage 2: a parsed sentence -> task clauses, the connectives between them, adverbs and
time bounds.

Structure words come from the lexicon; the dependency parse decides what the lexicon
cannot: where a verb phrase starts a new task without a connective ("go to (7,4) take
the cube"), what a pronoun refers to, and which verb an elided clause shares ("turn on
the lamp and the fire").
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field, replace

from spacy.tokens import Doc

from dialoguestl.nl.lexicon import LOCATIVE, NEGATING, Lexicon, Piece, alternatives, lexicon, time_phrases
from dialoguestl.nl.trace import watcher
from dialoguestl.nl.vocabulary import Vocabulary

_WORDS = lexicon()
_PUNCT = {",", ";", ":", ".", "!", "?", "-", "--", "\u2014", "\u2013"}
_NO_SPLIT_BEFORE = {"AUX", "VERB", "PART", "PRON", "DET", "SCONJ", "CCONJ", "ADV"}
_ADDRESSEE = ("you", "u")  # the one the sentence speaks to: the robot
SAID_ASIDE = ("filler", "any_order", "together", "choice")  # pieces that are not part of any task's words


@dataclass(frozen=True)
class TimeBound:
    seconds: int
    kind: str  # "within" (a deadline), "for" (a duration), "window" (the next N seconds: either) or "bare"
    text: str
    clause: int | None  # the clause it stands in, None if it stands alone
    edge: bool  # at the very start or end of the sentence


@dataclass
class RawClause:
    """A task clause in text order, before grounding."""

    tokens: list[int]
    text: str
    span: tuple[int, int]
    negated: bool = False
    adverbs: list[str] = field(default_factory=list)
    first: bool = False
    beforehand: bool = False  # "..., but turn on the light beforehand": it comes before the clause it joins
    # Why the clause is not a task, if it is not: "mention" ("the window, shut it": it names
    # what a later pronoun refers to), "reason" ("the oven is hot, so turn it off"),
    # "approach" ("walk to the oven and turn it off"), "else" ("if it is not hot, ...": the
    # rest of the "else" phrase), "header" ("do one of these things: A, B or C"),
    # "statement" ("it is dark in here - turn on the light").
    aside: str | None = None
    bare: bool = False  # "the window first, then ...": a thing named, not what to do with it
    locative: bool = False  # negated by "stay away from", "keep off": not to be at the place it names
    persists: bool = False  # "stay there", "don't let go of it", "remain seated": kept a while once reached
    stays_at: bool = False  # "do not leave it", "do not move off its cell": at the place it names, a while
    own_verb: bool = False  # its verb is in its text, not its tokens ("leave the key there"): none to borrow
    # A pronoun's other readings: the clause's text with each other earlier thing in its place,
    # nearest first (the language layer keeps the reading its classifier is surest of).
    readings: tuple[str, ...] = ()
    marker: str | None = None  # subordinator that opens it ("before", "if", ...)
    joiner: str | None = None  # coordinator linking it to the previous clause
    joiner_text: str | None = None
    marker_text: str | None = None
    connective_unknown: str | None = None  # a connective word the lexicon does not know
    locator: str | None = None  # where its thing is said to be, to tell which: "the box by the sink"


@dataclass(frozen=True)
class SplitSentence:
    text: str
    clauses: tuple[RawClause, ...]
    times: tuple[TimeBound, ...]
    adverbs: tuple[tuple[str, str, int | None], ...]  # (text, operator, clause)
    any_order: bool = False  # "in any order", "whichever first"
    choice: bool = False  # "one of these: ...": the listed tasks are alternatives
    together: bool = False  # "... at the same time": what "and" joins holds at one moment


def split(doc: Doc, lexicon: Lexicon, vocabulary: Vocabulary) -> SplitSentence:
    """The sentence's task clauses, connectives, adverbs and times, read with the domain's
    ``vocabulary`` (the verbs of its phrases, the words naming its things, and those with
    every other noun its phrases use)."""
    pieces = [_lasting(doc, p) if _a_things_state(doc, p, vocabulary) else p for p in _time_pieces(doc) + lexicon.pieces(doc)]
    pieces = [p for p in pieces if p is not None and not _a_determiner(doc, p) and not _a_preposition(doc, p)]
    pieces = _resolve(pieces)
    by_start = {piece.start: piece for piece in pieces}
    inside = vocabulary.inside_names(token.lower_ for token in doc)  # ("from the cold store": "store" no verb)
    segments: list[dict] = []
    current = _new_segment()
    i = 0
    while i < len(doc):
        piece = by_start.get(i)
        token = doc[i]
        if piece is None and token.text == "," and _unfinished(doc, current["content"], i, _hedged(doc, i, current, by_start)):
            i += 1  # "if the gate is, like, open": the predicate is still to come
            continue
        if piece is None and (token.text in _PUNCT or _arrow_head(doc, i)):
            segments.append(current)
            current = _new_segment()
            i += 1
            continue
        if piece is not None and (piece.kind == "remark" or _opens_purpose(doc, piece)):
            segments.append(current)  # "..., because it is dark", "..., so you do not trip"
            current = _new_segment()
            current["remark"] = True
            i = piece.end
            continue
        if piece is not None and piece.kind == "connective":
            segments.append(current)
            current = _new_segment()
            label = piece.label
            if label == "after" and piece.end < len(doc) and (doc[piece.end].tag_ == "VB" or (
                    doc[piece.end - 1].lower_ == "after" and (doc[piece.end].text in vocabulary.verbs
                                                              or doc[piece.end].lower_ in _WORDS["causatives"])
                    and doc[piece.end].tag_ not in ("VBG", "VBN", "VBD"))):
                label = "then"  # "and after go to the desk", "and after switch on": the adverb, afterwards
            end = piece.end
            if label == "after" and end + 1 < len(doc) and doc[end].lower_ == "it" and doc[end + 1].tag_ in ("VB", "VBP") \
                    and doc[end + 1].lemma_ in vocabulary.verbs:
                label, end = "then", end + 1  # "after it go to the desk": no verb agrees with "it"; after that
            current["connective"] = (label, doc[piece.start : end].text)
            i = end
            continue
        if piece is None and _unknown_connective(token, lexicon) and current["content"]:
            segments.append(current)
            current = _new_segment()
            current["connective"] = ("unknown", token.text)
            i += 1
            continue
        if piece is not None:
            if (piece.kind in ("negator", "persist") or piece.label == "G!") and (
                    _said_condition(doc, i, current, lexicon.subordinators) or _said_order(doc, i, current, vocabulary)):
                segments.append(current)  # "whenever you have the key stay off the rug", "take the box do not drop it"
                current = _new_segment()
            if piece.kind != "ignored":
                current["pieces"].append(piece)
            i = piece.end
            continue
        if i not in inside and (_starts_task(doc, i, current, vocabulary, lexicon.subordinators)
                                or _next_terse_order(doc, i, current, vocabulary)):
            segments.append(current)
            current = _new_segment()
        current["content"].append(i)
        i += 1
    segments.append(current)
    return _assemble(doc, segments, lexicon, vocabulary)


def _new_segment() -> dict:
    return {"connective": None, "pieces": [], "content": []}


def _time_pieces(doc: Doc) -> list[Piece]:
    pieces = []
    for phrase in time_phrases(doc.text):
        span = doc.char_span(phrase.start, phrase.end, alignment_mode="expand")
        if span is not None:
            pieces.append(Piece("time", f"{phrase.kind}:{phrase.seconds}", span.start, span.end))
    return pieces


def _unfinished(doc: Doc, content: list[int], comma: int, filler_next: bool = False) -> bool:
    """A thing and "is", and nothing yet of how it is; a pronoun and "is" too when filler set
    off by commas follows ("if it is, uh, already shut"; not "once it is, go ahead and ..."),
    and so is an auxiliary whose verb comes after the filler ("until you have, uh, sat down")."""
    before = doc[content[-1]] if content else None  # (the filler between is no content)
    if filler_next and before is not None and before.pos_ == "AUX" and before.head.i > comma:
        return True
    subjects = ("NOUN", "PROPN", "PRON") if filler_next else ("NOUN", "PROPN")
    return len(content) >= 2 and doc[content[-1]].lemma_ == "be" and any(
        doc[j].pos_ in subjects and doc[j].dep_.startswith("nsubj") for j in content)


def _hedged(doc: Doc, comma: int, segment: dict, by_start: dict[int, Piece]) -> bool:
    """Filler set off by commas beside this comma (", uh,")."""
    after = by_start.get(comma + 1)
    return (after is not None and after.kind in SAID_ASIDE and after.end < len(doc) and doc[after.end].text == ",") \
        or any(p.end == comma and p.kind in SAID_ASIDE for p in segment["pieces"])


def _a_determiner(doc: Doc, piece: Piece) -> bool:
    """"Grab either cube": a structure word the parse reads as a thing's determiner stays
    with the thing (it says which: any of them); so does one set aside right before a noun
    ("the key or either cube": the parse may take it for a conjunction)."""
    return piece.end - piece.start == 1 and piece.kind in ("connective", "ignored", "choice") and (
        doc[piece.start].dep_ == "det" or piece.kind == "ignored" and piece.end < len(doc) and doc[piece.end].pos_ == "NOUN")


def _a_preposition(doc: Doc, piece: Piece) -> bool:
    """"Open the desk next to it": a connective word the parse reads as the head of a
    preposition after it ("next to") says where, not when."""
    return piece.kind == "connective" and piece.end < len(doc) and doc[piece.end].dep_ == "prep" and \
        doc[piece.end].head.i in range(piece.start, piece.end)


def _arrow_head(doc: Doc, i: int) -> bool:
    """The ">" of an arrow ("->", "=>"): punctuation, like the dash before it."""
    return doc[i].text == ">" and i > 0 and doc[i - 1].text in ("-", "=")


def _a_things_state(doc: Doc, piece: Piece, vocabulary: Vocabulary) -> bool:
    """"The stove stays off": a locative negator with no place after it, or whose subject is
    one of the world's things (not the one who acts, not "the walls, stay away from them"),
    says how the thing is, not where to keep away from."""
    if piece.kind != "negator" or piece.label != LOCATIVE:
        return False
    after = doc[piece.end] if piece.end < len(doc) else None
    if after is None or after.is_punct and after.text != "(" or after.pos_ in ("SCONJ", "AUX", "VERB") or after.like_num or (
            after.pos_ == "ADP" and after.lower_ not in _WORDS["place_prepositions"]["words"]):
        return True  # "put out the stove, and it must stay off during 30 seconds", "stays off 20 s": no place to keep off
    verb = doc[piece.start]
    while True:
        subject = next((c for c in verb.children if c.dep_ in ("nsubj", "nsubjpass")), None)
        if subject is not None or verb.dep_ not in ("xcomp", "ccomp") or verb.head is verb:
            break
        verb = verb.head  # "the stove has to stay off": the subject of the verb it completes
    return (subject is not None and subject.lower_ in vocabulary.things and subject.lower_ not in _WORDS["actors"]
            and not any(t.is_punct for t in doc[min(subject.i, verb.i) : max(subject.i, verb.i)]))


def _lasting(doc: Doc, piece: Piece) -> Piece | None:
    """"It keeps off", "stays off 20 seconds": of a thing's state said with a locative
    negator's words, the persisting verb that opens it (lexicon 'persisting') still says the
    state lasts; the rest is the state."""
    verb = doc[piece.start]
    if verb.lower_ in _WORDS["persisting"] or verb.lemma_ in _WORDS["persisting"]:
        return Piece("persist", "persist", piece.start, piece.start + 1)
    return None


def _resolve(pieces: list[Piece]) -> list[Piece]:
    from dialoguestl.nl.lexicon import PRIORITY

    pieces = sorted(pieces, key=lambda p: (-(p.end - p.start) if p.kind != "time" else -1000, PRIORITY.index(p.kind)))
    taken: set[int] = set()
    chosen = []
    for piece in pieces:
        cells = set(range(piece.start, piece.end))
        if not cells & taken:
            chosen.append(piece)
            taken |= cells
    return sorted(chosen, key=lambda p: p.start)


def _unknown_connective(token, lexicon: Lexicon) -> bool:
    return token.pos_ in ("SCONJ", "CCONJ") and token.dep_ in ("mark", "cc") and not token.is_punct


def _starts_task(doc: Doc, i: int, segment: dict, vocabulary: Vocabulary, subordinators) -> bool:
    """A new verb phrase begins at ``i`` with no connective before it."""
    content = segment["content"]
    token = doc[i]
    condition = segment["connective"] is not None and segment["connective"][0] in subordinators
    if _condition_ends(doc, i, segment, subordinators):
        return True
    if condition and i >= 2 and doc[i - 1].lemma_ == "be" and doc[i - 2].lower_ == "you" and token.text in vocabulary.verbs:
        return True  # "if you are go to the desk": the condition said by its verb alone, then the order
    if condition and content == [i - 1] and token.text in vocabulary.verbs and (
            doc[i - 1].pos_ == "ADJ" or doc[i - 1].tag_ in ("VBN", "VBD") or doc[i - 1].lower_ in _WORDS["state_particles"]
            or _a_state_in_ing(doc[i - 1], segment)):
        return True  # "if open close it": the state alone, then the order
    # in a condition, only filler may come between ("if it is already out just grab the key")
    said_aside = {j for piece in segment["pieces"] if condition and piece.kind in ("filler", "ignored")
                  for j in range(piece.start, piece.end)}
    if len(content) < 2 or any(j not in said_aside for j in range(content[-1] + 1, i)):
        return False
    before = doc[content[-1]]
    if token.text not in vocabulary.verbs or before.text in _WORDS["no_task_after"]:
        return False
    if condition and (i + 1 == len(doc) or doc[i + 1].is_punct):
        return False  # "if you find the window open, shut it": the condition's last word, a state
    if condition and (before.pos_ not in ("AUX", "PART", "DET", "PRON") or before.text in _WORDS["state_particles"]):
        return True  # "if light on switch light off", "when the oven is on turn it off": the task follows
    if before.pos_ in _NO_SPLIT_BEFORE:
        return False
    if token.tag_ == "VBN" and doc[content[0]].text in _WORDS["causatives"]:
        return False  # "have the window shut": a causative's participle, not a new order
    if token.dep_ in ("ccomp", "xcomp") and token.head.i < i and token.head.i in content:
        return False  # "make the music stop playing": a verb that completes the one before
    start = min([*content, *(p.start for p in segment["pieces"])])
    if token.dep_ == "oprd" and start <= token.head.i < i:
        return False  # "leave the box open the whole time": how the verb before leaves it
    if token.pos_ == "VERB":
        return True
    # A verb the tagger missed ("if the gate is open close it"): only after a finished phrase.
    return token.pos_ in ("ADV", "NOUN", "PROPN", "ADJ") and before.pos_ in ("ADJ", "NUM", "PUNCT") and i + 1 < len(doc)


def _next_terse_order(doc: Doc, i: int, segment: dict, vocabulary: Vocabulary) -> bool:
    """"take key close box then sit": orders typed one after another with nothing between,
    where the tagger takes the verb for an adjective. An action verb right after an order's
    thing, with a thing of its own after it, begins the next order (not "leave the box open
    the whole time", "put it close to the box": no thing right after)."""
    content = segment["content"]
    if not content or content[-1] != i - 1 or doc[i].text not in vocabulary.verbs or doc[i - 1].lower_ not in vocabulary.things:
        return False
    if segment["connective"] is not None or doc[content[0]].text not in vocabulary.verbs:
        return False
    after = next((t for t in doc[i + 1 :] if t.pos_ not in ("DET", "ADJ") or t.lower_ in vocabulary.things), None)
    return after is not None and after.lower_ in vocabulary.things


def _a_state_in_ing(token, segment: dict) -> bool:
    """"If standing get the box", "if burning put it out": after "if", a participle (the
    tagger may take it for a noun) says a state (not "before grabbing hold of the key": what
    is done before)."""
    return segment["connective"][0] in _CONDITIONAL and token.lower_.endswith("ing")


def _condition_ends(doc: Doc, i: int, segment: dict, subordinators) -> bool:
    """"if the box is open you close it", "if it is lit it should be put out", "whenever you
    have the key stay off the rug": the verb the condition hangs on, or its subject,
    begins the order."""
    content, token = segment["content"], doc[i]
    if segment["connective"] is None or segment["connective"][0] not in subordinators or len(content) < 2:
        return False
    main = token.head if token.dep_ in ("nsubj", "nsubjpass") and token.head.i > i else token
    return (main is not token or token.pos_ in ("VERB", "AUX")) and any(
        doc[j].dep_ == "advcl" and doc[j].head == main for j in content)


def _said_order(doc: Doc, i: int, segment: dict, vocabulary: Vocabulary) -> bool:
    """An order said in full, its verb and what it acts on, right before ``i`` ("pick up the
    box do not drop it", "grab the key never go in the rug"): a negator or a persisting verb
    there begins another."""
    content = segment["content"]
    if not content or content[-1] != i - 1 or segment["pieces"] and segment["pieces"][-1].end > content[0]:
        return False
    last = doc[content[-1]]
    verb = doc[content[0]]
    return verb.text in vocabulary.verbs and verb.tag_ == "VB" and (
        last.dep_ in ("dobj", "pobj") and last.pos_ in ("NOUN", "PROPN") or last.pos_ == "PRON" or last.dep_ == "prt")


def _said_condition(doc: Doc, i: int, segment: dict, subordinators) -> bool:
    """A condition with its verb and something after it ("whenever you have the key"): a
    negator or a persisting verb after it ("never ...", "stay out of ...") begins the order."""
    content = segment["content"]
    if segment["connective"] is None or segment["connective"][0] not in subordinators:
        return False
    said = sorted(content + [j for piece in segment["pieces"] for j in range(piece.start, piece.end)])
    verbs = [j for j in said if doc[j].pos_ in ("VERB", "AUX")]  # its verb may be in a filler ("you have")
    return _condition_ends(doc, i, segment, subordinators) or bool(verbs and content) and verbs[0] < content[-1] < i


def _assemble(doc: Doc, segments: list[dict], lexicon: Lexicon, vocabulary: Vocabulary) -> SplitSentence:
    clauses: list[RawClause] = []
    times: list[TimeBound] = []
    adverbs: list[tuple[str, str, int | None]] = []
    pending: dict = {"pieces": [], "connective": None}
    watch = watcher("split", lambda: {"clause": clauses, "time": times, "adverb": adverbs})
    last_index = len(doc) - 1
    # "You have 10 seconds to ...": a bound after nothing but filler opens the sentence
    fillers = {i for segment in segments for p in segment["pieces"] if p.kind in SAID_ASIDE
               for i in range(p.start, p.end)}
    opening = next((i for i in range(len(doc)) if not doc[i].is_punct and i not in fillers), 0)
    for number, segment in enumerate(segments):
        content = _strip_fillers(doc, segment["content"], segment["pieces"])
        connective = segment["connective"] or pending["connective"]
        # "..., and if it is off, ...": the coordinator before a subordinator is kept as its joiner
        coordinator = pending["connective"] if segment["connective"] else None
        pieces = pending["pieces"] + segment["pieces"]
        # "go to (3,0), within 8 seconds. then ...", "go to (3,0), within 8 seconds, and then ...": the
        # bound, on its own before the end of a sentence or a connective, is the clause before's
        follows = next((s["connective"] for s in segments[number + 1 :] if s["content"] or s["connective"] or s["pieces"]),
                       None)
        if not content and clauses and segment["pieces"] and all(p.kind == "time" for p in segment["pieces"]) \
                and segment["connective"] is None and (_ends_a_sentence(doc, segment["pieces"][-1].end)
                                                       or follows is not None and follows[0] not in lexicon.subordinators):
            for piece in segment["pieces"]:
                times.append(_time_bound(doc, piece, len(clauses) - 1, piece.end - 1 >= last_index
                                         or _only_punct_after(doc, piece.end)))
            continue
        if not content:
            pending = {"pieces": pieces, "connective": connective}
            continue
        pending = {"pieces": [], "connective": None}
        clause = RawClause(content, _text(doc, content), _span(doc, content))
        clause.bare = all(doc[i].pos_ in ("DET", "NOUN", "PROPN", "PUNCT") for i in content)
        said = sorted(content + [j for piece in segment["pieces"] for j in range(piece.start, piece.end)])
        if segment.get("remark") and not _obliges(doc, said):  # (its modal may be in a filler: "so you have to")
            clause.aside = "remark"
        if connective is not None:
            kind, words = connective
            if kind.endswith(NEGATING):  # "..., without touching the stove": a clause negated
                kind = kind[: -len(NEGATING)]
                clause.negated = True
            if kind == "unknown":
                clause.connective_unknown = words
            elif kind in lexicon.subordinators:
                clause.marker, clause.marker_text = kind, words
                if coordinator is not None and coordinator[0] not in lexicon.subordinators | {"unknown"}:
                    clause.joiner, clause.joiner_text = coordinator
            else:
                clause.joiner, clause.joiner_text = kind, words
        index = len(clauses)
        for piece in pieces:
            words = doc[piece.start : piece.end].text
            if piece.kind == "negator":
                clause.negated = True
                clause.locative |= piece.label == LOCATIVE
            elif piece.kind == "adverb":
                clause.adverbs.append(piece.label)
                adverbs.append((words, piece.label, index))
                if piece.label == "G!":
                    clause.negated = True
            elif piece.kind == "first":
                clause.first = True
            elif piece.kind == "persist" and clauses and piece.end < len(doc) and doc[piece.end].is_punct \
                    and doc[piece.end].lower_ in (",", ";", ".") and not clauses[-1].negated:
                clauses[-1].persists = True  # "end up in the hall and stay, never ...": the stay ends the one before
            elif piece.kind == "persist" and piece.label != "at" and _places_a_thing(doc, clause):
                clause.text = f"{words.lower()} {clause.text}"  # "leave the key there": put it there
                clause.own_verb = True
            elif piece.kind == "persist":
                clause.persists = True
                clause.stays_at |= piece.label == "at"
            elif piece.kind == "beforehand":
                clause.beforehand = True
            elif piece.kind == "not_required":  # "..., you do not need to pick it up": no task
                clause.aside = "not required"
            elif piece.kind == "reason" and clauses and piece.end <= content[0]:
                clauses[-1].aside = "reason"
            elif piece.kind == "time":
                edge = piece.start <= opening or piece.end - 1 >= last_index or _only_punct_after(doc, piece.end)
                times.append(_time_bound(doc, piece, index, edge))
        clauses.append(clause)
    # Structure words after the last clause ("..., please", "..., always") belong to it.
    if clauses and pending["pieces"]:
        last = clauses[-1]
        for piece in pending["pieces"]:
            words = doc[piece.start : piece.end].text
            if piece.kind == "adverb":
                last.adverbs.append(piece.label)
                adverbs.append((words, piece.label, len(clauses) - 1))
                last.negated |= piece.label == "G!"
            elif piece.kind == "negator":
                last.negated = True
                last.locative |= piece.label == LOCATIVE
            elif piece.kind == "beforehand":
                last.beforehand = True
            elif piece.kind == "persist":  # "go to (6,4) and don't move for 10 seconds"
                last.persists = True
            elif piece.kind == "time":
                times.append(_time_bound(doc, piece, len(clauses) - 1, True))
    watch("assemble")  # (the clauses as the segments give them)
    _drop_consequent_then(clauses)
    watch("_drop_consequent_then")
    _locating_phrases(doc, clauses, vocabulary)
    watch("_locating_phrases")
    _state_conditions(doc, clauses, vocabulary)
    watch("_state_conditions")
    _elliptical_conditions(doc, clauses, vocabulary)
    watch("_elliptical_conditions")
    _topic_states(doc, clauses, vocabulary)
    watch("_topic_states")
    _going_to(doc, clauses)
    watch("_going_to")
    _share_verbs(doc, clauses, vocabulary)
    watch("_share_verbs")
    _set_aside_indifference(doc, clauses, vocabulary)  # (its "not" denies no choice: "not fussed which")
    watch("_set_aside_indifference")
    _share_negation_in_choices(clauses)
    watch("_share_negation_in_choices")
    _resolve_pronouns(doc, clauses, vocabulary)
    watch("_resolve_pronouns")
    _causative_complements(doc, clauses)
    watch("_causative_complements")
    _set_aside_statements(doc, clauses, times, vocabulary)
    watch("_set_aside_statements")
    _set_aside_remarks(doc, clauses, vocabulary)
    watch("_set_aside_remarks")
    times, adverbs = _about_the_clause_before(doc, clauses, times, adverbs, vocabulary)
    watch("_about_the_clause_before")
    times = _set_aside_checks(doc, clauses, times)
    watch("_set_aside_checks")
    times = _for_each_consequence(doc, clauses, times, vocabulary)
    watch("_for_each_consequence")
    _mark_approaches(doc, clauses)
    watch("_mark_approaches")
    _end_else_phrases(doc, clauses)
    watch("_end_else_phrases")
    adverbs = _always_of_the_order(clauses, adverbs)
    watch("_always_of_the_order")
    kinds = {p.kind for segment in segments for p in segment["pieces"] if not _names_some(doc, p)}
    any_order = _leaves_the_order_open(doc, clauses, vocabulary) or "any_order" in kinds
    return SplitSentence(doc.text, tuple(clauses), tuple(times), tuple(adverbs), any_order, "choice" in kinds,
                         "together" in kinds)


def _always_of_the_order(clauses: list[RawClause], adverbs: list) -> list:
    """"Do not sit on the stool while the desk is lit, at any point": an "always" said after
    a condition it ends is the order's (the one before a trailing condition, else the one
    after), not the condition's."""
    for number, clause in enumerate(clauses):
        if clause.marker not in ("while", *_CONDITIONAL) or clause.negated or "G" not in clause.adverbs:
            continue
        main = number - 1 if number > 0 else number + 1
        if main >= len(clauses) or clauses[main].marker or clauses[main].aside or "G" in clauses[main].adverbs:
            continue
        clause.adverbs = [a for a in clause.adverbs if a != "G"]
        clauses[main].adverbs.append("G")
        adverbs = [(words, label, main if at == number and label == "G" else at) for words, label, at in adverbs]
    return adverbs


def _leaves_the_order_open(doc: Doc, clauses: list[RawClause], vocabulary: Vocabulary) -> bool:
    """"..., whichever you get to first", "you decide which comes first": a part of the
    sentence that names nothing of the world and has a word of indifference and one of
    order (lexicon 'any_order_cues') leaves the order open; it is no task."""
    cues, said = _WORDS["any_order_cues"], False

    def leaves_it_open(words) -> bool:
        if _names_the_world(words, vocabulary) or any(c.isdigit() for t in words for c in t.text):
            return False
        return _says_any(words, cues["indifference"]) and _says_any(words, cues["order"])

    for number, clause in enumerate(clauses):
        # the words after it, set off by punctuation, that make no clause: "..., does not matter which one first"
        end = clauses[number + 1].tokens[0] if number + 1 < len(clauses) else len(doc)
        after = doc[clause.tokens[-1] + 1 : end]
        if len(after) > 1 and after[0].is_punct and leaves_it_open(after):
            said = True
        if clause.marker or clause.aside not in (None, "remark", "relative"):
            continue
        # with the filler before it ("you decide"), or the words since the last stop ("; which first, it does not matter")
        start = clause.tokens[0]
        while start > (clauses[number - 1].tokens[-1] + 1 if number else 0) and doc[start - 1].text not in (";", ".", "!", "?", ":"):
            start -= 1
        indifferent = _says_any(doc[clause.tokens[0] : clause.tokens[-1] + 1], cues["indifference"])
        if leaves_it_open(_said_around(doc, clauses, number)) or indifferent and leaves_it_open(doc[start : clause.tokens[-1] + 1]):
            clause.aside, said = "any order", True
    return said


def _says_any(words, phrases) -> bool:
    """One of the phrases is among the words, word for word ("not matter" in "it does not matter")."""
    text = f" {' '.join(t.lower_ for t in words)} "
    return any(f" {phrase} " in text for phrase in phrases)


def _names_some(doc: Doc, piece: Piece) -> bool:
    """"step in one of the puddles": a choice word after a verb or a preposition, with no
    list announced after it, picks among things, not among tasks."""
    if piece.kind != "choice" or piece.start == 0:
        return False
    before = doc[piece.start - 1]
    announced = any(t.text in (":", "(") or t.like_num for t in doc[piece.end : piece.end + 4])  # ": A, B", "(2,3), ..."
    return before.pos_ in ("VERB", "ADP") and not announced


_CONDITIONAL = ("if", "unless")
_CONDITION_MARKS = (":", "?", ">")  # "box open: close it", "box shut? open it", "box open -> close it"


def _state_conditions(doc: Doc, clauses: list[RawClause], vocabulary: Vocabulary) -> None:
    """"Box open: close it. Box shut? Open it.", "box open -> close it": how a thing is, set
    off by a colon, a question mark or an arrow before an order, is the order's condition
    (not "box open -> desk lit": a list of states, one after another; nor "light off -> sit
    -> stand up": a chain of arrows, steps one after another)."""
    def arrow(first: RawClause, second: RawClause) -> bool:
        return any(_arrow_head(doc, i) for i in range(first.tokens[-1] + 1, second.tokens[0]))

    for number, (before, after) in enumerate(zip(clauses, clauses[1:])):
        if before.marker or before.aside or after.marker or after.joiner or not before.tokens or not after.tokens:
            continue
        if arrow(before, after) and (number > 0 and clauses[number - 1].tokens and before.joiner is None
                                     and arrow(clauses[number - 1], before)
                                     or number + 2 < len(clauses) and clauses[number + 2].tokens
                                     and clauses[number + 2].joiner is None and arrow(after, clauses[number + 2])):
            continue  # (not "box open -> shut it, else -> sit": the arrow after "else" opens its order)
        end = before.tokens[-1] + 1  # the punctuation right after it (then perhaps "do not")
        while end < after.tokens[0] and (doc[end].is_punct or doc[end].text == ">"):
            end += 1
        between = doc[before.tokens[-1] + 1 : end]
        if not any(t.text in _CONDITION_MARKS for t in between):
            continue
        if _says_a_state(doc, before, vocabulary) and _is_order(doc, after, vocabulary):
            before.marker, before.marker_text = "if", between.text


def _elliptical_conditions(doc: Doc, clauses: list[RawClause], vocabulary: Vocabulary) -> None:
    """"When you are not at the desk, go there; when you already are, ...": a condition with
    nothing but its verb says the last condition's state again, with its own sign. One with
    nothing but a state ("check the box; if open, shut it", "if box open take the key, if
    closed open it") is about the thing named last before it."""
    last = None
    for number, clause in enumerate(clauses):
        if clause.marker != "if":
            continue
        words = [doc[i] for i in clause.tokens]
        if last is not None and any(t.lemma_ == "be" for t in words) and all(
                t.pos_ in ("PRON", "AUX", "PART") or t.lower_ in _WORDS["elliptical_adverbs"]["words"] for t in words):
            clause.text = last.text
        elif all(t.pos_ in ("ADJ", "ADV", "PART") or t.tag_ in ("VBN", "VBD") or t.lower_ in _WORDS["state_particles"]
                 or t.tag_ == "VBG" and len(words) == 1 for t in words):  # "if burning"
            earlier = [c for c in (last, *reversed(clauses[:number])) if c is not None]
            thing = next((doc[i].lower_ for c in earlier for i in reversed(c.tokens) if doc[i].lower_ in vocabulary.things), None)
            if thing is not None:
                clause.text = f"{thing} {clause.text}"
        last = clause


def _topic_states(doc: Doc, clauses: list[RawClause], vocabulary: Vocabulary) -> None:
    """"Box: never open. Desk: never lit.", "the box, like, has to stay shut": a thing named,
    then how it is (or is not to be) with no thing of its own, after a colon or as a
    predicate with no subject: the state is the thing's."""
    for before, after in zip(clauses, clauses[1:]):
        if before.marker or before.aside or after.marker or not before.bare or not before.tokens or not after.tokens:
            continue
        if not any(doc[i].lower_ in vocabulary.things for i in before.tokens):
            continue
        predicate = doc[after.tokens[0]].tag_ in ("VBZ", "VBP", "VBD", "MD") and not any(
            doc[i].dep_ in ("nsubj", "nsubjpass", "expl") for i in after.tokens)
        if ":" not in doc[before.tokens[-1] + 1 : after.tokens[0]].text and not predicate:
            continue
        if any(doc[i].lower_ in vocabulary.things or doc[i].tag_ == "VB" and doc[i].lemma_ in vocabulary.verbs for i in after.tokens):
            continue
        after.text = f"{before.text} {after.text}"
        before.aside = "mention"


_LOCATING = {kind: sorted((tuple(p.split()) for p in _WORDS["locating"][kind]), key=len, reverse=True)
             for kind in ("prepositions", "relatives", "apart")}


def _locating_phrases(doc: Doc, clauses: list[RawClause], vocabulary: Vocabulary) -> None:
    """"Pick up the box over by the sink", "turn off the stove at the back, next to
    the sink", "grab the mug that sits near the desk": words after the thing acted on that
    say where it is (lexicon 'locating') tell which one is meant; they are no part of what
    to do. They go from the clause, and the place they name is its ``locator``. Not after a
    verb of going or of putting ("bring the key to the desk"), nor one the domain does not
    act with ("i want the mug on the desk")."""
    def phrase_at(words: list[str], k: int, kind: str) -> int:
        return next((len(p) for p in _LOCATING[kind] if tuple(words[k : k + len(p)]) == p), 0)

    for number, clause in enumerate(clauses):
        tokens = clause.tokens
        words = [doc[i].lower_ for i in tokens]
        said = phrase_at(words, 0, "apart")
        before = clauses[number - 1] if number else None
        if said and before is not None and before.aside is None and clause.joiner is None and not clause.persists \
                and _place_words(doc, tokens, said) == len(tokens) \
                and _names_the_world([doc[i] for i in tokens[said:]], vocabulary) and clause.marker is None \
                and any(doc[i].lower_ in vocabulary.things for i in before.tokens):
            clause.aside = "locator"  # "the stove at the back, next to the sink": where, said again
            before.locator = before.locator or _text(doc, tokens[said:])
            continue
        looked = _CHECKING.match(" ".join(words))  # "take a look at the stove by the key": what is looked at
        verb = main_verb(doc, tokens)
        verb = tokens[0] if verb is None else verb  # (the tagger may miss a verb: "then pick up ...")
        lemma, particle = doc[verb].lemma_, any(c.dep_ == "prt" for c in doc[verb].children)
        acts = doc[verb].text in vocabulary.verbs or lemma in vocabulary.verbs  # (on a thing where it is: not "want it on the desk")
        if not looked and (not acts or lemma in _WORDS["motion_verbs"] or lemma in _WORDS["locating"]["placing"] and not particle):
            continue
        opening = len(looked.group(0).split()) if looked else 0
        head = next((k for k, i in enumerate(tokens) if k >= opening and i > (verb if not looked else -1)
                     and (doc[i].pos_ in ("NOUN", "PROPN") or doc[i].lower_ in vocabulary.things)
                     and not _CELL_TEXT.fullmatch(doc[i].text)), None)
        if head is None:
            continue
        while head + 1 < len(tokens) and (doc[tokens[head + 1]].pos_ in ("NOUN", "PROPN") or words[head + 1] in vocabulary.things):
            head += 1  # the whole name: "the gas stove"
        if any(c.dep_ == "poss" for c in doc[tokens[head]].children):
            continue  # "get your hands on the box": no thing of the world's
        start = head + 1 + phrase_at(words, head + 1, "relatives")
        said = phrase_at(words, start, "prepositions")
        if not said:
            continue
        end = _place_words(doc, tokens, start + said)
        place = [doc[i] for i in tokens[start + said : end]]
        # (a place named by its words; a cell stays: "the box at (7,4)" is read as said)
        if not place or any(t.like_num or t.text == "(" for t in place) or not (
                _names_the_world(place, vocabulary) or len(place) == 1 and place[0].pos_ == "PRON"):
            continue
        unchanged = clause.text == _text(doc, tokens)
        modifier = _text(doc, tokens[head + 1 : end])
        clause.locator = None if place[0].pos_ == "PRON" else " ".join(t.text for t in place)
        clause.tokens = tokens[: head + 1] + tokens[end:]
        clause.text = _text(doc, clause.tokens) if unchanged else clause.text.replace(f" {modifier}", "", 1)


def _place_words(doc: Doc, tokens: list[int], start: int) -> int:
    """Where the words naming a place that begin at ``tokens[start]`` end: a run with no gap
    of determiners, adjectives (a participle too: "the charging station"), nouns, numbers
    and brackets."""
    end = start
    while end < len(tokens) and (end == start or tokens[end] == tokens[end - 1] + 1) and (doc[tokens[end]].pos_ in (
            "DET", "ADJ", "NOUN", "PROPN", "NUM", "PRON") or doc[tokens[end]].text in ("(", ")")
            or doc[tokens[end]].dep_ in ("amod", "compound")):
        end += 1
    return end


def _says_a_state(doc: Doc, clause: RawClause, vocabulary: Vocabulary) -> bool:
    """"box open", "the box is open", "green box in hand", "not plugged": a thing (or, negated,
    nothing) and how it is, with no order in it."""
    tokens = [doc[i] for i in clause.tokens if doc[i].pos_ != "DET"]
    if clause.negated and len(tokens) <= 2 and all(t.pos_ in ("VERB", "ADJ", "ADV", "ADP", "PART") for t in tokens):
        return True  # "not plugged?"
    named = 0
    while named < len(tokens) and (tokens[named].pos_ in ("ADJ", "NOUN", "PROPN", "NUM")
                                   or tokens[named].lower_ in vocabulary.things):
        named += 1
    if not any(t.lower_ in vocabulary.things for t in tokens[:named]):
        return False
    rest = tokens[named:]
    if not rest and tokens[named - 1].lower_ in vocabulary.things:
        return False  # "the box: open it": a thing named, not how it is
    return not any(t.tag_ == "VB" and (t.lemma_ in vocabulary.verbs or t.lower_ in vocabulary.verbs) for t in rest)


def _is_order(doc: Doc, clause: RawClause, vocabulary: Vocabulary) -> bool:
    """A prohibition, or its first word (past "then", "just") is one of the world's verbs."""
    if clause.negated:
        return True
    first = next((doc[i] for i in clause.tokens if doc[i].pos_ not in ("ADV", "INTJ", "PUNCT")), None)
    return first is not None and (first.lower_ in vocabulary.verbs or first.lemma_ in vocabulary.verbs)


def _time_bound(doc: Doc, piece: Piece, clause: int, edge: bool) -> TimeBound:
    kind, seconds = piece.label.split(":")
    return TimeBound(int(seconds), kind, doc[piece.start : piece.end].text, clause, edge)


def _ends_a_sentence(doc: Doc, end: int) -> bool:
    """Nothing follows but the end, or a full stop (or "!", "?", ";") before what comes next."""
    return end >= len(doc) or doc[end].text in (".", "!", "?", ";")


def _only_punct_after(doc: Doc, end: int) -> bool:
    return all(token.is_punct for token in doc[end:])


def _strip_fillers(doc: Doc, content: list[int], pieces: list[Piece]) -> list[int]:
    """Content tokens without the filler pieces at either end (fillers inside stay)."""
    fillers = {i for piece in pieces if piece.kind in SAID_ASIDE for i in range(piece.start, piece.end)}
    if not fillers:
        return content
    tokens = sorted(set(content) | fillers)
    while tokens and tokens[0] in fillers:
        tokens.pop(0)
    while tokens and tokens[-1] in fillers:
        tokens.pop()
    return tokens


def _text(doc: Doc, tokens: list[int]) -> str:
    return " ".join(doc[i].text for i in tokens)


def _span(doc: Doc, tokens: list[int]) -> tuple[int, int]:
    return doc[tokens[0]].idx, doc[tokens[-1]].idx + len(doc[tokens[-1]])


def _drop_consequent_then(clauses: list[RawClause]) -> None:
    """In "if A, then B" the 'then' only marks the consequent."""
    for before, clause in zip(clauses, clauses[1:]):
        if before.marker == "if" and clause.joiner == "then":
            clause.joiner = clause.joiner_text = None


def _places_a_thing(doc: Doc, clause: RawClause) -> bool:
    """"(leave) the key there", "(leave) it at (2,5)": a thing and a place, not a state."""
    place = _PLACE_PRONOUN_WORDS.search(clause.text) or _CELL_TEXT.search(clause.text)
    return bool(place) and any(doc[i].pos_ in ("NOUN", "PROPN", "PRON") for i in clause.tokens
                               if doc[i].idx - doc[clause.tokens[0]].idx < place.start())


def _participle(token) -> bool:
    """"seated", "connected" (tagged a participle or an adjective made of one), not "dry"."""
    return token.tag_ == "VBN" or (token.tag_ == "JJ" and token.lower_.endswith("ed"))


def _has_verb(doc: Doc, tokens: list[int]) -> bool:
    return any(doc[i].pos_ in ("VERB", "AUX") for i in tokens)


_STATE_ANAPHOR = re.compile(rf"(?:(?:{alternatives(_WORDS['pronouns'])}) )?"
                            rf"(?:{alternatives(_WORDS['state_anaphors']['phrases'])})")
_CHECKING = re.compile(rf"(?:{alternatives(_WORDS['checking']['verbs'])})\b")
_ASKING_WHETHER = re.compile(rf"\b(?:{alternatives(_WORDS['checking']['whether'])})$")
_RESTATING = re.compile(rf"(?:{alternatives(_WORDS['restating']['phrases'])})")
_DONE = re.compile(rf"(?:{alternatives(_WORDS['done_anaphors']['phrases'])})")
_PLACE_PRONOUN_WORDS = re.compile(rf"\b(?:{alternatives(_WORDS['place_pronouns'])})\b")
_PLACE_PRONOUN = re.compile(rf"(?:on |at |in )?(?:{alternatives(_WORDS['place_pronouns'])})")
_CELL_TEXT = re.compile(r"\( \d+,\d+ \)|\( \d+ , \d+ \)")


def _share_verbs(doc: Doc, clauses: list[RawClause], vocabulary: Vocabulary) -> None:
    """"turn on the lamp and the fire": the second clause borrows "turn on"; in a list
    ("go to the lamp, the charger, or the door") every item does. A list item that is only
    a cell takes the whole phrase before with its cell in place ("put the key down at
    (2,5), (3,5) or (4,5)": "put the key down at (3,5)")."""
    heads: dict[int, str] = {}  # clause -> the verb phrase it opens with, its own or borrowed
    for number, (before, clause) in enumerate(zip(clauses, clauses[1:]), start=1):
        head = heads.get(number - 1) or _head(doc, before, vocabulary)
        # "A, B, or C" (not "if A, B": the comma after a condition ends it)
        listed = clause.joiner is None and clause.connective_unknown is None and before.marker is None
        if clause.own_verb or clause.aside == "locator":  # (where the thing before is: no order)
            continue
        if clause.marker and _DONE.fullmatch(doc[clause.tokens[0]:clause.tokens[-1] + 1].text):
            clause.text = before.text  # "put out the stove, and before it is done ...": the stove out
            if clause.marker == "if":  # "... and when that is done, ...": not a condition, a time
                clause.marker = "once"
            continue
        if clause.persists and (_STATE_ANAPHOR.fullmatch(clause.text) or all(
                _participle(doc[i]) or doc[i].tag_ == "RP" for i in clause.tokens)):
            clause.text = before.text  # "open the box and keep it that way", "plug in and stay connected"
            continue
        if clause.persists and _PLACE_PRONOUN.fullmatch(clause.text):  # "stay where you are", "wait there"
            clause.text = "be there"
            continue
        if clause.persists and not _has_verb(doc, clause.tokens):
            thing = next((doc[i].lower_ for i in reversed(before.tokens) if doc[i].lower_ in vocabulary.things), None)
            if thing and all(doc[i].lower_ in _WORDS["state_particles"] for i in clause.tokens):
                clause.text = f"the {thing} {clause.text}"  # "stove off in 10 s, stays off 20 s": the stove's state
            elif clause.stays_at:  # "do not leave the desk"
                clause.text = "be at " + clause.text
            elif doc[clause.tokens[0]].pos_ in ("ADP", "ADV", "SCONJ"):  # "stay (right there) at the desk"
                clause.text = "be " + clause.text
            continue  # the verb that says to stay is its own
        if (clause.joiner not in ("and", "or", "then") and not listed) or clause.marker or _has_verb(doc, clause.tokens) \
                or _states(doc, clause.tokens) or doc[clause.tokens[0]].lower_ in vocabulary.verbs:
            # ("charge after": the tagger's noun is an order's verb, said first)
            continue
        if _CELL_TEXT.fullmatch(clause.text) and _CELL_TEXT.search(before.text):
            clause.text = _CELL_TEXT.sub(clause.text, before.text, count=1)
        elif head:
            clause.text = head + " " + clause.text
            heads[number] = head
        if before.negated and not clause.negated and (clause.joiner in ("and", "or") or listed):
            # "never touch the stove or the sink", "stay away from the desk and the bed"
            clause.negated, clause.locative = True, before.locative
            clause.adverbs = clause.adverbs or list(before.adverbs)
    _share_destinations(doc, clauses, heads)


def _share_destinations(doc: Doc, clauses: list[RawClause], heads: dict[int, str]) -> None:
    """"bring the box, the key or the cup to the desk": where the last thing of a list that
    shares one verb goes is where each of them goes (those that say no place of their own)."""
    prepositions = _WORDS["place_prepositions"]["words"]

    def place(clause: RawClause) -> int | None:
        return next((i for i in clause.tokens if doc[i].lower_ in prepositions and doc[i].dep_ in ("prep", "dative")), None)

    last = len(clauses) - 1
    while last > 0:
        first = last
        while first in heads:
            first -= 1  # back to the clause whose verb the list borrows
        start = place(clauses[last]) if first < last else None
        if start is not None:
            tail = _text(doc, [i for i in clauses[last].tokens if i >= start])
            for item in clauses[first:last]:
                if place(item) is None:
                    item.text = f"{item.text} {tail}"
        last = first - 1


def _states(doc: Doc, tokens: list[int]) -> bool:
    """"lamp on", "the fire off": a thing and the state it is to be in, a clause with no verb
    to borrow."""
    last = doc[tokens[-1]]
    return len(tokens) > 1 and last.text in _WORDS["state_particles"] and doc[tokens[-2]].pos_ in ("NOUN", "PROPN")


def _going_to(doc: Doc, clauses: list[RawClause]) -> None:
    """"To the desk first, then ...": a place after a bare motion preposition, with no
    verb, is going there."""
    inside = {i for clause in clauses for i in clause.tokens}
    for clause in clauses:
        start = clause.tokens[0]
        if start == 0 or _has_verb(doc, clause.tokens) or start - 1 in inside or clause.persists:
            continue  # (not "hang on to it": the preposition of a persisting verb)
        before = doc[start - 1]
        if before.lower_ in _WORDS["motion_prepositions"] and (start == 1 or start - 2 not in inside
                                                                or doc[start - 2].is_punct):
            clause.text = f"go {before.lower_} {clause.text}"
            clause.own_verb = True


def _share_negation_in_choices(clauses: list[RawClause]) -> None:
    """"You must not douse the fire, light the lamp, or charge": a negation before a list
    of alternatives denies each of them, each with its own verb too (with 'and', "do not
    run and walk slowly", the second is an order of its own)."""
    start = 0
    while start < len(clauses):
        end = start + 1
        while end < len(clauses) and clauses[end].marker is None and clauses[end].connective_unknown is None and (
                clauses[end].joiner == "or" or clauses[end].joiner is None and clauses[end - 1].marker is None):
            end += 1
        run = clauses[start:end]
        first = run[0]
        if first.negated and first.aside is None and any(c.joiner == "or" for c in run[1:]):
            for clause in run[1:]:
                if not clause.negated:
                    clause.negated, clause.locative = True, first.locative
                    clause.adverbs = clause.adverbs or list(first.adverbs)
        start = end


def _head(doc: Doc, clause: RawClause, vocabulary: Vocabulary) -> str | None:
    """The action verb and its particles a clause opens with ("turn on", "go to"), after the
    one who acts and a modal if it names them ("the robot has to reach", "you must go to")."""
    head = []
    tokens = clause.tokens
    verb = main_verb(doc, tokens)
    if verb is not None and all(doc[i].lower_ in (*_WORDS["actors"], *_ADDRESSEE) or doc[i].pos_ in ("DET", "AUX", "PART")
                                or doc[i].lemma_ in _WORDS["obligation_verbs"] for i in tokens[: tokens.index(verb)]):
        tokens = tokens[tokens.index(verb):]
    for i in tokens:
        if doc[i].pos_ in ("VERB", "ADP", "PART") and (not head or doc[head[-1]].pos_ in ("VERB", "ADP", "PART")):
            head.append(i)
        else:
            break
    if head and doc[head[0]].pos_ == "VERB" and doc[head[0]].text in vocabulary.verbs:
        return _text(doc, head)
    return None


_PRONOUNS = re.compile(rf"\b({alternatives(_WORDS['pronouns'])})\b")


def _resolve_pronouns(doc: Doc, clauses: list[RawClause], vocabulary: Vocabulary) -> None:
    """"If the gate is open, close it": 'it' becomes 'the gate' (the nearest other noun, one
    naming something of the world first; in its clause, the last one outside a prepositional
    phrase: "there is a box in the hall";
    where the parse finds no noun phrase, "that box -", "box off first", the last word
    naming one of the domain's things). Not the one who acts: in "until it picks up the
    box", 'it' is the robot."""
    mentions, places = [], set()  # places: clauses whose only mention is a preposition's object
    for index, clause in enumerate(clauses):
        tokens = set(clause.tokens)
        chunks = [chunk for chunk in doc.noun_chunks if chunk.root.i in tokens and chunk.root.pos_ in ("NOUN", "PROPN")]
        # one naming something of the world first ("take a look at the box": the box, not the look)
        chunks = [c for c in chunks if _names_the_world([c.root], vocabulary)] or chunks
        direct = [_of_a_thing(doc, chunk, vocabulary) for chunk in chunks if chunk.root.dep_ != "pobj"]
        if chunks and not direct:
            places.add(index)
        direct = direct or chunks
        named = [i for i in clause.tokens if doc[i].lower_ in vocabulary.things]
        if direct or not named:
            # (a thing its text was given: "check the stove, if on put out": "stove on")
            given = [word for word in clause.text.split() if word in vocabulary.things]
            mentions.append(direct[-1].text if direct else given[-1] if given else None)
            continue
        modifiers = [i for i in clause.tokens if i < named[-1]]  # "that box": the whole phrase
        whole = all(doc[i].pos_ in ("DET", "ADJ", "NUM") for i in modifiers)
        mentions.append(_text(doc, [*modifiers, named[-1]]) if whole else doc[named[-1]].lower_)
    for index, clause in enumerate(clauses):
        if index and clauses[index - 1].marker in _CONDITIONAL and mentions[index - 1] and clause.tokens[0] > 0 \
                and doc[clause.tokens[0]].text in vocabulary.verbs and doc[clause.tokens[0]].lower_ not in _WORDS["motion_verbs"] \
                and all(doc[i].pos_ in ("VERB", "ADP", "PART", "ADV") for i in clause.tokens):
            clause.text = f"{clause.text} {mentions[index - 1]}"  # "stove on? put out": the thing of the condition
            continue
        if index and clauses[index - 1].marker in _CONDITIONAL and mentions[index - 1] and clause.marker is None \
                and all(doc[i].lower_ in _WORDS["state_particles"] or doc[i].pos_ == "ADJ" for i in clause.tokens):
            clause.text = f"{mentions[index - 1]} {clause.text}"  # "if on -> off": the condition's thing, off
            continue
        if not _PRONOUNS.search(clause.text):
            continue
        pronouns = [doc[i] for i in clause.tokens if _PRONOUNS.fullmatch(doc[i].lower_)]
        if _acts(doc, clause, vocabulary):
            if len(_PRONOUNS.findall(clause.text)) < 2:
                continue
            # "before it has it": the one who acts, then the thing
            clause.text = _PRONOUNS.sub("you", clause.text, count=1)
            pronouns = pronouns[1:]
        nearest = next((j for j in range(index - 1, -1, -1) if mentions[j]), None)
        pronoun = pronouns[0] if pronouns else None
        if pronoun is not None and pronoun.dep_ == "dobj" and not clause.locative:
            # "take the box, and do not step on the rug before you have it": what is acted on
            # is a thing acted on before, not a place gone to or kept off (unless it is kept
            # off: "do not climb onto the desks, keep off them")
            nearest = next((j for j in range(index - 1, -1, -1) if mentions[j] and j not in places), nearest)
        if clause.marker in _CONDITIONAL or clause.joiner == "else":
            # "if the box is open shut it, and if it is shut ...", "..., if not, open it": the
            # thing the conditions are about (not the last one named in the order between)
            nearest = next((j for j in range(index - 1, -1, -1) if mentions[j] and clauses[j].marker in _CONDITIONAL),
                           nearest)
        later = [m for m in mentions[index + 1 :] if m]
        antecedent = mentions[nearest] if nearest is not None else (later[0] if later else None)
        if antecedent:
            others = [m for m in dict.fromkeys(mentions[j] for j in range(index - 1, -1, -1) if mentions[j])
                      if m != antecedent]
            clause.readings = tuple(_PRONOUNS.sub(m, clause.text, count=1) for m in others)
            clause.text = _PRONOUNS.sub(antecedent, clause.text, count=1)
            # "if it is off, turn it on": the same thing; "carry it to the rug, drop it there": what
            # the pronoun stands for, not the place it is carried to
            mentions[index] = antecedent if index in places or not mentions[index] else mentions[index]
        if nearest is None:
            continue
        named = clauses[nearest]
        if named.marker is None and named.joiner is None and (named.text == antecedent or (
                nearest == index - 1 and _is_statement(doc, named) and not _what_is_to_be(doc, clauses, nearest))):
            named.aside = "mention"  # "the gate, close it", "the gate is open; close it"


def _of_a_thing(doc: Doc, chunk, vocabulary: Vocabulary):
    """"get hold of the box", "take care of the box": the thing the noun is of."""
    of = next((child for child in chunk.root.children if child.dep_ == "prep" and child.lower_ == "of"), None)
    thing = next((child for child in of.children if child.dep_ == "pobj"), None) if of is not None else None
    if thing is None or thing.lower_ not in vocabulary.things:
        return chunk
    return next((c for c in doc.noun_chunks if c.root == thing), chunk)


def _acts(doc: Doc, clause: RawClause, vocabulary: Vocabulary) -> bool:
    """The clause's first pronoun is the subject of a verb with an object ("it picks up the
    box", "whenever it has the key"), or of an action verb done somewhere ("it arrives at
    the desk"); not "it is going": a thing can go."""
    pronoun = next((doc[i] for i in clause.tokens if _PRONOUNS.fullmatch(doc[i].lower_)), None)
    if pronoun is None or pronoun.dep_ not in ("nsubj", "nsubjpass") or pronoun.head.pos_ != "VERB":
        return False  # ("until it is plugged into the socket": it, the one who acts, is)
    verb = pronoun.head
    if verb.dep_ in ("ccomp", "xcomp") and verb.head.lemma_ in _WORDS["causatives"]:
        return False  # "make it stop in 10 seconds": what is made to, not the one who acts
    if any(child.dep_ == "dobj" for child in verb.children):  # "whenever it has the box": things do not
        return True
    # (a place it is done at, not a time: "it should be put out within 5 seconds" is the stove)
    return (verb.lemma_ in vocabulary.verbs or verb.lower_ in vocabulary.verbs) and any(
        child.dep_ == "prep" and child.i > verb.i and not any(t.like_num for t in child.subtree) for child in verb.children)


def _set_aside_statements(doc: Doc, clauses: list[RawClause], times: list[TimeBound],
                          vocabulary: Vocabulary) -> None:
    """"It is dark in here - turn on the light", "there is a box at (7,4), go and get it":
    how a thing is (or "it", "there"), said before an order, is why or where, not a task;
    not what is to be: "see to it that the box is open, then ...", "make sure the box is
    open, then ..." (an order's verb before it), "the box is open within 10 seconds, then
    ..." (a deadline for it), "your first stop is (2,5)" (an order said as a plan)."""
    for number, clause in enumerate(clauses):
        if clause.marker or clause.aside or clause.negated or not _is_statement(doc, clause):
            continue
        start = clause.tokens[0]
        if start > 0 and doc[start - 1].lower_ == "that":
            continue
        if _what_is_to_be(doc, clauses, number) or any(t.clause == number and t.kind == "within" for t in times):
            continue
        subject = next((doc[i] for i in clause.tokens if doc[i].dep_ in ("nsubj", "expl")), None)
        if subject is None or not (subject.lower_ in vocabulary.things or subject.lower_ in ("it", "there")):
            continue
        # the next clause with a verb ("it is dark and chilly in here - turn on the light")
        after = next((c for c in clauses[number + 1:] if _has_verb(doc, c.tokens)), None)
        if after is None or after.marker:
            continue
        first = next((doc[i] for i in after.tokens if doc[i].pos_ not in ("ADV", "INTJ", "PUNCT")), None)
        if first is not None and first.tag_ == "VB":  # an order: its verb first ("just turn on ...")
            clause.aside = "statement"


def _causative_complements(doc: Doc, clauses: list[RawClause]) -> None:
    """"Do not let the box be open": what is let (or made) to be is the clause's state, with
    its own subject ("the box be open"); the causative verb says nothing of it."""
    for clause in clauses:
        verb = doc[clause.tokens[0]]
        said = f"{verb.lower_} "
        if len(clause.tokens) < 3 or verb.lower_ not in _WORDS["causatives"] or not clause.text.startswith(said):
            continue
        complement = next((c for c in verb.children if c.dep_ in ("ccomp", "xcomp") and c.i > verb.i), None)
        if complement is not None and any(c.dep_ in ("nsubj", "nsubjpass") for c in complement.children):
            clause.text = clause.text.removeprefix(said)
            clause.readings = tuple(r.removeprefix(said) for r in clause.readings)


def _what_is_to_be(doc: Doc, clauses: list[RawClause], number: int) -> bool:
    """"Make sure the box is shut", "see to it that it is shut": a state said after an order's
    verb (in the filler before the clause) is what is to be, not how things are (nor is
    "keep in mind where the desks are": what to know)."""
    clause = clauses[number]
    start = _said_around(doc, clauses, number).start
    subject = next((i for i in clause.tokens if doc[i].dep_ in ("nsubj", "nsubjpass", "expl")), clause.tokens[0])
    return any(t.tag_ == "VB" for t in doc[start : clause.tokens[0]]) and not any(
        t.tag_ in ("WRB", "WP", "WDT") for t in doc[start:subject])


def _opens_purpose(doc: Doc, piece: Piece) -> bool:
    """"Open the desk first so you do not get stuck": a reason word with a subject after it
    opens what the order is for (not "the stove is hot, so turn it off": an order after it)."""
    return piece.kind == "reason" and piece.end < len(doc) and doc[piece.end].dep_ in ("nsubj", "nsubjpass")


def _obliges(doc: Doc, tokens: list[int]) -> bool:
    """"..., so you must shut it": a modal or "has to" makes a clause an order, whatever opens it;
    so does a wish for someone to act ("so i need you to get to the hall")."""
    future = _WORDS["remarks"]["future"]
    wishes = _WORDS["remarks"]["wish_verbs"]
    return any(doc[i].tag_ == "MD" and doc[i].lower_ not in future or doc[i].lemma_ in _WORDS["obligation_verbs"]
               and i + 1 < len(doc) and doc[i + 1].lower_ == "to"
               or doc[i].lemma_ in wishes and i + 2 < len(doc) and doc[i + 1].pos_ == "PRON" and doc[i + 2].lower_ == "to"
               for i in tokens)


def _set_aside_remarks(doc: Doc, clauses: list[RawClause], vocabulary: Vocabulary) -> None:
    """"..., the cat is behind it", "..., you will drop it", "..., it is right there": said
    beside the orders, joined to them by nothing but punctuation, a clause with a subject of
    its own (and no modal of obligation) that tells of someone the world does not have, of
    what will happen to the one who acts, or where or how a thing just named is. The clauses
    after it go with it ("you will short circuit if you get wet")."""
    remarks = [number for number, clause in enumerate(clauses) if _is_remark(doc, clauses, number, vocabulary)]
    if len(remarks) == sum(clause.aside is None for clause in clauses):
        return  # nothing left to do: more likely an order said in a way not foreseen
    for number in remarks:
        clause = clauses[number]
        clause.aside = "remark"
        after = clauses[number + 1] if number + 1 < len(clauses) else None
        if after is not None and after.joiner in ("and", "but") and _says_of_itself(doc, after):
            after.aside = "remark"  # "the cat is behind it and I would hate to wake it": the same remark, on
        if after is not None and after.marker and after.joiner is None and after.aside is None and (
                number + 2 == len(clauses) or clauses[number + 2].joiner is not None):
            after.aside = "remark"  # its condition ("if you get wet"), with no order of its own


def _set_aside_indifference(doc: Doc, clauses: list[RawClause], vocabulary: Vocabulary) -> None:
    """"Do one of these, I'm not fussed which: ...", "take a mug, i do not care which": a
    clause that names nothing of the world, with a word of indifference (lexicon
    'any_order_cues') and "which", says the choice is free; it is no task."""
    for number, clause in enumerate(clauses):
        words = _with_its_opening(doc, clauses, number)
        # (the thing chosen may be named: "which corner is not important")
        rest = [t for t in words if not (t.i > 0 and doc[t.i - 1].lower_ in ("which", "whichever"))]
        if clause.aside or clause.marker or _names_the_world(rest, vocabulary) or not _says_any(words, ["which"]) \
                or any(t.like_num for t in words):
            continue
        if _says_any(words, _WORDS["any_order_cues"]["indifference"]):
            clause.aside = "remark"


def _about_the_clause_before(doc: Doc, clauses: list[RawClause], times: list[TimeBound], adverbs: list[tuple],
                             vocabulary: Vocabulary) -> tuple[list[TimeBound], list[tuple]]:
    """"..., which must happen within 5 seconds", "... . do it in 5 seconds": a clause opened
    by a relative pronoun that names nothing of the world, or an order only to do what the
    clause before says (lexicon 'restating'), tells when that clause is done. Its bounds and
    adverbs are that clause's; it is no task."""
    moved: dict[int, int] = {}
    for number, clause in enumerate(clauses[1:], start=1):
        first = doc[clause.tokens[0]]
        said = _with_its_opening(doc, clauses, number)  # with "do" of "do it"
        relative = first.tag_ == "WDT" and first.head.dep_ == "relcl" and not _names_the_world(said, vocabulary)
        own = doc[clause.tokens[0] : clause.tokens[-1] + 1].text.lower()
        restated = _RESTATING.fullmatch(said.text.lower()) or _DONE.fullmatch(own)  # "make sure it is done in 5 s"
        if clause.aside or clause.marker or not (relative or restated):
            continue
        clause.aside = "relative"
        moved[number] = moved.get(number - 1, number - 1)
        clauses[moved[number]].adverbs.extend(clause.adverbs)
    if not moved:
        return times, adverbs
    times = [replace(t, clause=moved.get(t.clause, t.clause)) for t in times]
    adverbs = [(words, label, moved.get(index, index)) for words, label, index in adverbs]
    return times, adverbs


def _set_aside_checks(doc: Doc, clauses: list[RawClause], times: list[TimeBound]) -> list[TimeBound]:
    """"within 10 seconds check the stove, and if it is on, turn it off", "if it is on, turn it
    off; check it in the first 10 seconds": looking at a thing (lexicon 'checking') in a
    sentence with a condition is no task; a bound said with it is the whole task's."""
    if not any(clause.marker in _CONDITIONAL for clause in clauses):
        return times
    checks = set()
    for number, clause in enumerate(clauses):
        start = clause.tokens[0]
        while start > 0 and not doc[start - 1].is_punct:
            start -= 1  # the words since the last punctuation: "figure out if"
        before = [t.lower_ for t in doc[start : clause.tokens[0]]]
        mark = next((k for k in range(len(before) - 1, -1, -1) if before[k] in ("if", "whether")), None)
        if clause.marker == "if" and clause.aside is None and mark and _ASKING_WHETHER.search(" ".join(before[:mark])):
            clause.aside = "check"  # "figure out if you are at the desk. if you are not, ...": what is checked
            checks.add(number)
            continue
        said = _with_its_opening(doc, clauses, number).text.lower()  # with "please", "do not forget to"
        if clause.aside is None and clause.marker is None and not clause.negated and (
                _CHECKING.match(said) or _CHECKING.match(clause.text) or _CHECKING.match(_from_its_verb(doc, clause))
                and any(doc[i].pos_ in ("NOUN", "PRON") for i in clause.tokens)):  # (its thing said: not "..., checking")
            clause.aside = "check"
            checks.add(number)
    return [replace(t, clause=None, edge=True) if t.clause in checks else t for t in times]


def _for_each_consequence(doc: Doc, clauses: list[RawClause], times: list[TimeBound],
                          vocabulary: Vocabulary) -> list[TimeBound]:
    """"If the box is open, shut it; if not, take the key. Do whichever it is within 5 seconds",
    "..., and 5 seconds for whichever one applies": in a sentence with conditions, a clause
    that names nothing of the world but whichever consequence it is (lexicon
    'each_consequence') is no task; its bound (said in it, or just before it) is each
    consequence's that has none."""
    if not any(clause.marker in _CONDITIONAL for clause in clauses):
        return times
    for number, clause in enumerate(clauses):
        words = [doc[i] for i in clause.tokens]
        if clause.aside or clause.marker or _names_the_world(words, vocabulary) or not any(
                t.lower_ in _WORDS["each_consequence"]["words"] for t in words):
            continue
        start = doc[clauses[number - 1].tokens[-1]].idx if number else 0
        own = [t for t in times if t.clause == number or t.clause == number - 1
               and start < doc.text.find(t.text, start) < doc[clause.tokens[0]].idx]  # "and 5 seconds for whichever"
        bounded = {t.clause for t in times if t not in own}
        consequences = [i for i, c in enumerate(clauses) if i != number and c.aside is None and c.marker is None
                        and i not in bounded]
        if len(own) != 1 or not consequences:
            continue
        clause.aside = "each consequence"
        times = [t for t in times if t not in own] + [replace(own[0], clause=i, edge=False) for i in consequences]
    return times


def _from_its_verb(doc: Doc, clause: RawClause) -> str:
    """The clause's words from its verb on, the verb in its plain form: "the robot has to
    check the box", "would you mind checking the box": "check the box" (no verb of
    obligation: "has to")."""
    verb = main_verb(doc, clause.tokens)
    if verb is None:
        return ""
    return " ".join(doc[i].lemma_ if i == verb else doc[i].lower_ for i in clause.tokens if i >= verb)


def main_verb(doc: Doc, tokens: list[int]) -> int | None:
    """The first verb among the tokens that is not one of obligation ("has to check": check)."""
    return next((i for i in tokens if doc[i].pos_ == "VERB" and doc[i].lemma_ not in _WORDS["obligation_verbs"]), None)


def _says_of_itself(doc: Doc, clause: RawClause) -> bool:
    """A clause with a subject of its own, neither the one who acts nor a thing of the world
    ("... and i never like leaving it on"), with no modal of obligation."""
    subject = next((doc[i] for i in clause.tokens if doc[i].dep_ in ("nsubj", "nsubjpass")
                    and doc[i].head.i in clause.tokens), None)
    return subject is not None and subject.pos_ == "PRON" and subject.lower_ not in (*_ADDRESSEE, "it") \
        and not _obliges(doc, clause.tokens)


def _is_remark(doc: Doc, clauses: list[RawClause], number: int, vocabulary: Vocabulary) -> bool:
    clause = clauses[number]
    if clause.aside or clause.marker or clause.joiner or clause.connective_unknown or not any(
            other.aside is None for other in clauses[:number]):
        return False
    # its subject may be in words set aside as filler before it ("you will ..."), what it says
    # of a choice in filler after it ("any one of them will do")
    span = _said_around(doc, clauses, number)
    said = f" {' '.join(t.lower_ for t in span)} "
    if any(f" {phrase} " in said for phrase in _WORDS["remarks"]["will_do"]) and not _names_the_world(span, vocabulary):
        return True  # "any one of them will do"
    subject = next((t for t in span if t.i <= clause.tokens[-1] and t.dep_ in ("nsubj", "nsubjpass", "expl")
                    and t.head.i in clause.tokens and t.i < t.head.i), None)
    if subject is None:
        return False
    tokens = list(doc[min(subject.i, clause.tokens[0]) : clause.tokens[-1] + 1])
    first = next((t for t in tokens if t.pos_ not in ("ADV", "INTJ", "CCONJ", "PUNCT")), subject)
    if first.i < subject.i and first.tag_ in ("VB", "MD") or _obliges(doc, [t.i for t in tokens]):
        return False  # an order, or a question that asks for one ("could you ...")
    if _what_is_to_be(doc, clauses, number):
        return False
    word = subject.lower_
    if _is_statement(doc, clause) and any(t.lower_ in _WORDS["remarks"]["approvals"] for t in tokens):
        return True  # "any corner is fine": the choice is free
    if word in _ADDRESSEE:  # what will happen: "you will drop it" (not "if it is on, you will shut it":
        # an order after a condition that opens the sentence); how you are: "you are in timeout"
        future = any(t.tag_ == "MD" and t.lower_ in _WORDS["remarks"]["future"] and t.i > subject.i for t in tokens)
        unworldly = subject.head.lemma_ == "be" and not _names_the_world(tokens, vocabulary)
        return (clauses[number - 1].marker is None or number > 1) and (future or unworldly)
    if word in ("it", "that", "this", "there"):  # where or how a thing is: "it is right there"
        return _is_statement(doc, clause)
    if subject.pos_ == "PRON":  # "i always look for it there", "we are having guests"
        if word in ("i", "we"):  # not what the speaker wants: "i want the box open", "we need the stove lit";
            # but why: "i need the desk lit to find it" (a thing wanted for what the speaker will do)
            wish = subject.head
            return wish.lemma_ not in _WORDS["remarks"]["wish_verbs"] or any(
                c.dep_ == "advcl" and any(a.lower_ == "to" for a in c.children) for c in wish.children)
        return not _names_the_world(tokens, vocabulary)
    return subject.pos_ in ("NOUN", "PROPN") and not _names_the_world(tokens, vocabulary) and not any(
        t.lower_ in _WORDS["actors"] or t.like_num for t in tokens)  # "the cat is behind it"


def _said_around(doc: Doc, clauses: list[RawClause], number: int):
    """The words of a clause with the filler about it: from the last punctuation after the
    clause before (or the start) to the next clause (or the end)."""
    clause = clauses[number]
    start = clauses[number - 1].tokens[-1] + 1 if number else 0
    while any(doc[i].is_punct for i in range(start, clause.tokens[0])):
        start += 1
    end = clauses[number + 1].tokens[0] if number + 1 < len(clauses) else len(doc)
    return doc[start:end]


def _with_its_opening(doc: Doc, clauses: list[RawClause], number: int):
    """The words of a clause with the filler before it ("do" of "do it", "please")."""
    return doc[_said_around(doc, clauses, number).start : clauses[number].tokens[-1] + 1]


def _names_the_world(tokens, vocabulary: Vocabulary) -> bool:
    return any(t.lower_ in vocabulary.nouns or t.lemma_ in vocabulary.nouns for t in tokens)


def _is_statement(doc: Doc, clause: RawClause) -> bool:
    """"There is a fire", "the fire is burning": says how things are, in the present, with
    no modal or "has to" that would make it an order, and no word of when ("at some point
    the fire is off": a state to reach)."""
    tokens = [doc[i] for i in clause.tokens]
    if clause.adverbs:
        return False
    if tokens[0].pos_ in ("VERB", "AUX") or any(t.tag_ == "MD" or t.lemma_ in _WORDS["obligation_verbs"] for t in tokens):
        return False
    return any(t.lemma_ == "be" and t.tag_ in ("VBZ", "VBP") for t in tokens) and not any(t.tag_ == "VBN" for t in tokens)


_APPROACH = re.compile(rf"^(?:{alternatives(_WORDS['motion_verbs'])})(?: (?:{alternatives(_WORDS['motion_particles'])}))?"
                       rf"(?: (?:{alternatives(_WORDS['motion_prepositions'])}))?(?P<place>(?: [a-z]+)*)$")


_ALL_DETERMINERS = frozenset(w for kind, words in _WORDS["determiners"].items() if kind != "about"
                             for phrase in words for w in phrase.split())


def _mark_approaches(doc: Doc, clauses: list[RawClause]) -> None:
    """"Walk over to the window and shut it", "head over and open it": going to the thing
    the next clause acts on is part of that act, not a task of its own. The next clause
    takes over how the approach was joined to what came before. Not going "there" when
    the last place named is a cell ("there is a box at (7,4); go there and pick it up"):
    a cell is a task of its own."""
    for number, (clause, after) in enumerate(zip(clauses, clauses[1:])):
        match = _APPROACH.match(clause.text)
        if match is None or doc[clause.tokens[-1]].pos_ not in ("NOUN", "PROPN", "ADV", "PRON") or clause.negated or clause.marker or after.marker or after.joiner not in (None, "and", "then") or after.aside:
            continue
        if match["place"].split() == ["there"] and any(_CELL_TEXT.search(c.text) for c in clauses[number - 1: number]):
            continue
        place = [w for w in match["place"].split() if w != "there" and w not in _ALL_DETERMINERS]
        if any(w not in after.text.split() for w in place) or _APPROACH.match(after.text):
            continue  # another place ("go to the green one, then the blue one"), or going on
        clause.aside = "approach"
        after.joiner, after.joiner_text = clause.joiner, clause.joiner_text
        after.connective_unknown = clause.connective_unknown
        after.first |= clause.first


def _end_else_phrases(doc: Doc, clauses: list[RawClause]) -> None:
    """"..., if it is not hot, open it": "hot" only ends the "else" phrase "if it is not";
    the clause after it is what to do otherwise."""
    for clause, after in zip(clauses, clauses[1:]):
        if clause.joiner != "else" or after.joiner not in (None, "then") or after.marker:
            continue  # ("..., if it is not on, then grab the key": the consequent's 'then')
        if all(doc[i].pos_ in ("ADJ", "VERB", "ADV", "ADP", "PART", "PUNCT") for i in clause.tokens):
            clause.aside = "else"
            after.joiner, after.joiner_text = clause.joiner, f"{clause.joiner_text} {clause.text}"
