// error: tests/bad/unterminated_doc_comment.nut:2:1: error: unterminated comment
/** A class
class A { }
