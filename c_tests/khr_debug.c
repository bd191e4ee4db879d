/* khr_debug: GL_KHR_debug on an OSMesa context (not a debug context, so debug
 * output starts disabled). The limits and initial state; glDebugMessageInsert
 * and glGetDebugMessageLog (the log's order and size, a buffer too small, NULL
 * arrays); GL errors as messages (their fields, not their text, which is each
 * implementation's own); glDebugMessageControl by severity and by ID and its
 * errors; debug groups (their messages, controls that end with the group,
 * stack overflow and underflow); the callback (its fields, its user
 * parameter, GL called from inside it, GL_DEBUG_OUTPUT_SYNCHRONOUS);
 * object labels on textures, buffers, display lists, queries and
 * framebuffer objects (truncation, removal, deleted and invalid names, too
 * long labels); the KHR_debug calls between glBegin and glEnd, in display
 * lists and across glPushAttrib; bad lengths, NULL buffers and huge counts.
 * The image is only a clear. */
#define GL_GLEXT_PROTOTYPES 1
#include "common.h"

static const char *debug_name(GLenum e)
{
    switch (e) {
    case GL_DEBUG_SOURCE_API: return "API";
    case GL_DEBUG_SOURCE_WINDOW_SYSTEM: return "WINDOW_SYSTEM";
    case GL_DEBUG_SOURCE_SHADER_COMPILER: return "SHADER_COMPILER";
    case GL_DEBUG_SOURCE_THIRD_PARTY: return "THIRD_PARTY";
    case GL_DEBUG_SOURCE_APPLICATION: return "APPLICATION";
    case GL_DEBUG_SOURCE_OTHER: return "SOURCE_OTHER";
    case GL_DEBUG_TYPE_ERROR: return "ERROR";
    case GL_DEBUG_TYPE_DEPRECATED_BEHAVIOR: return "DEPRECATED";
    case GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR: return "UNDEFINED";
    case GL_DEBUG_TYPE_PORTABILITY: return "PORTABILITY";
    case GL_DEBUG_TYPE_PERFORMANCE: return "PERFORMANCE";
    case GL_DEBUG_TYPE_OTHER: return "OTHER";
    case GL_DEBUG_TYPE_MARKER: return "MARKER";
    case GL_DEBUG_TYPE_PUSH_GROUP: return "PUSH_GROUP";
    case GL_DEBUG_TYPE_POP_GROUP: return "POP_GROUP";
    case GL_DEBUG_SEVERITY_HIGH: return "HIGH";
    case GL_DEBUG_SEVERITY_MEDIUM: return "MEDIUM";
    case GL_DEBUG_SEVERITY_LOW: return "LOW";
    case GL_DEBUG_SEVERITY_NOTIFICATION: return "NOTIFICATION";
    default: return "?";
    }
}

static GLint get_int(GLenum pname)
{
    GLint v = -7;
    glGetIntegerv(pname, &v);
    return v;
}

static void print_counts(const char *what)
{
    printf("%s: logged %d, next length %d, group depth %d\n", what,
           get_int(GL_DEBUG_LOGGED_MESSAGES),
           get_int(GL_DEBUG_NEXT_LOGGED_MESSAGE_LENGTH),
           get_int(GL_DEBUG_GROUP_STACK_DEPTH));
}

/* Whether to print an error message's text up to its "(" (softgl's texts are
 * Mesa's there: "GL_INVALID_ENUM in glEnable(...)"), else only its first word
 * (the error: the rest is where Mesa's and softgl's words differ). */
static int text_prefix;

/* Without the next message's length (an error's, whose text differs). */
static void print_logged(const char *what)
{
    printf("%s: logged %d, group depth %d\n", what, get_int(GL_DEBUG_LOGGED_MESSAGES),
           get_int(GL_DEBUG_GROUP_STACK_DEPTH));
}

/* The ID Mesa gives every GL error's message (one ID for all of them). */
static GLuint error_id;
static int error_id_known;

static void print_message(const char *what, GLenum source, GLenum type, GLuint id,
                          GLenum severity, GLsizei length, const char *text)
{
    printf("%s: %s %s %s", what, debug_name(source), debug_name(type), debug_name(severity));
    if (type == GL_DEBUG_TYPE_ERROR && source == GL_DEBUG_SOURCE_API) {
        /* Only that the ID is the same for every error, and that the text is
         * as long as it says and names a GL error. */
        if (!error_id_known) {
            error_id = id;
            error_id_known = 1;
            printf(" [the first error's id is %u]", id);
        }
        printf(" (error id %s, text %s, begins \"%.*s\")\n",
               id == error_id ? "as before" : "different",
               (GLsizei)strlen(text) + 1 == length ? "length ok" : "length wrong",
               text_prefix ? (int)strcspn(text, "(") : (int)strcspn(text, " "), text);
    } else {
        printf(" id %u length %d \"%s\"\n", id, length, text);
    }
}

/* Fetches and prints every logged message (one at a time, with a buffer). */
static void drain(const char *what)
{
    char text[4200];
    GLenum source, type, severity;
    GLuint id;
    GLsizei length;
    while (glGetDebugMessageLog(1, sizeof text, &source, &type, &id, &severity, &length, text) == 1)
        print_message(what, source, type, id, severity, length, text);
    ct_check(what);
}

static void insert(GLenum source, GLenum type, GLuint id, GLenum severity, const char *text)
{
    glDebugMessageInsert(source, type, id, severity, -1, text);
}

static void app(GLuint id, GLenum severity, const char *text)
{
    insert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, id, severity, text);
}

/* The callback's record. */
static int calls;
static int token;
static int bad_user;
static GLint depth_in_callback;
static GLenum error_in_callback;
static int nest;

static void APIENTRY on_message(GLenum source, GLenum type, GLuint id, GLenum severity,
                                GLsizei length, const char *message, const void *user)
{
    char copy[4200];
    calls++;
    if (user != &token)
        bad_user++;
    /* GL may be called from the callback; the error a message reports is not yet
     * glGetError's. */
    depth_in_callback = get_int(GL_DEBUG_GROUP_STACK_DEPTH);
    error_in_callback = glGetError();
    if (nest) {
        nest = 0;
        glViewport(0, 0, -1, -1);
    }
    /* The text need not end at `length` for inserted messages (Mesa hands on the
     * program's buffer): print `length` bytes. */
    if (length < 0 || length >= (GLsizei)sizeof copy) {
        printf("callback: length %d\n", length);
        return;
    }
    memcpy(copy, message, (size_t)length);
    copy[length] = 0;
    print_message("  callback", source, type, id, severity, length + 1, copy);
}

static void print_label(const char *what, GLenum identifier, GLuint name, GLsizei size)
{
    char label[300];
    GLsizei length = -5;
    memset(label, '#', sizeof label);
    label[sizeof label - 1] = 0;
    glGetObjectLabel(identifier, name, size, &length, label);
    printf("%s: length %d \"%.40s\"\n", what, length, label);
    ct_check(what);
}

static void labels(void)
{
    char long_label[301];
    GLuint tex, tex2, buf[2], list, query, fbo, rb;
    GLsizei length = -5;
    char small[8];

    memset(long_label, 'x', 300);
    long_label[300] = 0;

    /* Textures are objects once bound. */
    glGenTextures(1, &tex);
    glObjectLabel(GL_TEXTURE, tex, -1, "texture before bind");
    ct_check("label a generated texture");
    glBindTexture(GL_TEXTURE_2D, tex);
    print_label("bound texture, no label", GL_TEXTURE, tex, 64);
    glObjectLabel(GL_TEXTURE, tex, -1, "my texture");
    ct_check("label a texture");
    print_label("texture label", GL_TEXTURE, tex, 64);
    print_label("bufSize 4", GL_TEXTURE, tex, 4);
    print_label("bufSize 1", GL_TEXTURE, tex, 1);
    print_label("bufSize 0", GL_TEXTURE, tex, 0);
    print_label("bufSize -1", GL_TEXTURE, tex, -1);
    glGetObjectLabel(GL_TEXTURE, tex, 64, &length, NULL);
    printf("NULL label: length %d\n", length);
    ct_check("NULL label");
    glGetObjectLabel(GL_TEXTURE, tex, sizeof small, NULL, small);
    printf("NULL length: \"%s\"\n", small);
    ct_check("NULL length");
    glObjectLabel(GL_TEXTURE, tex, 2, "my texture");
    print_label("length 2", GL_TEXTURE, tex, 64);
    glObjectLabel(GL_TEXTURE, tex, 5, "ab\0cd");
    print_label("length 5 with a NUL inside", GL_TEXTURE, tex, 64);
    glObjectLabel(GL_TEXTURE, tex, 0, "ignored");
    print_label("length 0", GL_TEXTURE, tex, 64);
    glObjectLabel(GL_TEXTURE, tex, -1, "again");
    glObjectLabel(GL_TEXTURE, tex, -1, NULL);
    print_label("NULL removes", GL_TEXTURE, tex, 64);
    glObjectLabel(GL_TEXTURE, tex, 255, long_label);
    print_label("255 characters", GL_TEXTURE, tex, 300);
    glObjectLabel(GL_TEXTURE, tex, -1, "kept?");
    glObjectLabel(GL_TEXTURE, tex, 256, long_label);
    ct_check("label of length 256");
    print_label("after length 256", GL_TEXTURE, tex, 300);
    glObjectLabel(GL_TEXTURE, tex, -1, "kept?");
    glObjectLabel(GL_TEXTURE, tex, -1, long_label);
    ct_check("NUL-terminated label of 300");
    print_label("after 300", GL_TEXTURE, tex, 300);
    glObjectLabel(GL_TEXTURE, 999, -1, "nothing");
    ct_check("label texture 999");
    print_label("get texture 999", GL_TEXTURE, 999, 64);
    glObjectLabel(GL_TEXTURE, 0, -1, "default");
    ct_check("label texture 0");
    glObjectLabel(GL_TEXTURE_2D, tex, -1, "bad identifier");
    ct_check("label identifier GL_TEXTURE_2D");
    print_label("get identifier GL_TEXTURE_2D", GL_TEXTURE_2D, tex, 64);
    print_label("get bufSize -1 of texture 999", GL_TEXTURE, 999, -1);
    glObjectLabel(GL_TEXTURE, tex, -1, "doomed");
    glDeleteTextures(1, &tex);
    print_label("deleted texture", GL_TEXTURE, tex, 64);
    glGenTextures(1, &tex2);
    glBindTexture(GL_TEXTURE_2D, tex2);
    print_label("new texture", GL_TEXTURE, tex2, 64);
    glDeleteTextures(1, &tex2);

    /* Buffers, bound. */
    glGenBuffers(2, buf);
    glBindBuffer(GL_ARRAY_BUFFER, buf[0]);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buf[1]);
    glObjectLabel(GL_BUFFER, buf[0], -1, "vertices");
    glObjectLabel(GL_BUFFER, buf[1], 7, "indices and more");
    ct_check("label buffers");
    print_label("buffer 0", GL_BUFFER, buf[0], 64);
    print_label("buffer 1", GL_BUFFER, buf[1], 64);
    print_label("buffer 12345", GL_BUFFER, 12345, 64);
    glObjectLabel(GL_BUFFER, 12345, -1, "x");
    ct_check("label buffer 12345");
    glDeleteBuffers(2, buf);
    print_label("deleted buffer", GL_BUFFER, buf[0], 64);

    /* Display lists, queries, framebuffers, renderbuffers. */
    list = glGenLists(1);
    glObjectLabel(GL_DISPLAY_LIST, list, -1, "a list");
    print_label("display list", GL_DISPLAY_LIST, list, 64);
    glDeleteLists(list, 1);
    print_label("deleted list", GL_DISPLAY_LIST, list, 64);
    glGenQueries(1, &query);
    glObjectLabel(GL_QUERY, query, -1, "a query");
    print_label("query", GL_QUERY, query, 64);
    glDeleteQueries(1, &query);
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glObjectLabel(GL_FRAMEBUFFER, fbo, -1, "an fbo");
    print_label("framebuffer", GL_FRAMEBUFFER, fbo, 64);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &fbo);
    print_label("deleted framebuffer", GL_FRAMEBUFFER, fbo, 64);
    glGenRenderbuffers(1, &rb);
    glBindRenderbuffer(GL_RENDERBUFFER, rb);
    glObjectLabel(GL_RENDERBUFFER, rb, -1, "an rb");
    print_label("renderbuffer", GL_RENDERBUFFER, rb, 64);
    glDeleteRenderbuffers(1, &rb);

    /* Kinds with no objects of that name. */
    print_label("shader 1", GL_SHADER, 1, 64);
    print_label("program 1", GL_PROGRAM, 1, 64);
    print_label("sampler 1", GL_SAMPLER, 1, 64);
    print_label("program pipeline 1", GL_PROGRAM_PIPELINE, 1, 64);
    print_label("transform feedback 1", GL_TRANSFORM_FEEDBACK, 1, 64);

    /* Sync objects: none by that pointer. */
    glObjectPtrLabel(&token, -1, "not a sync");
    ct_check("glObjectPtrLabel(not a sync)");
    glGetObjectPtrLabel(&token, 64, &length, small);
    ct_check("glGetObjectPtrLabel(not a sync)");
    glGetObjectPtrLabel(&token, -1, &length, small);
    ct_check("glGetObjectPtrLabel(bufSize -1)");
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(64, 64);
    const char *ext = (const char *)glGetString(GL_EXTENSIONS);
    char text[4200], big[5000];
    GLenum sources[16], types[16], severities[16];
    GLuint ids[16], control_ids[2] = {5, 6};
    GLsizei lengths[16];
    GLboolean b = 7;
    GLfloat f = -1;
    GLvoid *p = &token;
    GLuint n, i, list;

    printf("GL_KHR_debug listed: %d\n", strstr(ext, "GL_KHR_debug ") != NULL);
    printf("GL_ARB_debug_output listed: %d\n", strstr(ext, "GL_ARB_debug_output ") != NULL);

    /* Initial state and limits. */
    printf("GL_DEBUG_OUTPUT enabled %d, synchronous %d\n", glIsEnabled(GL_DEBUG_OUTPUT),
           glIsEnabled(GL_DEBUG_OUTPUT_SYNCHRONOUS));
    printf("context flags %d\n", get_int(GL_CONTEXT_FLAGS));
    printf("max message length %d, logged messages %d, group depth %d, label length %d\n",
           get_int(GL_MAX_DEBUG_MESSAGE_LENGTH), get_int(GL_MAX_DEBUG_LOGGED_MESSAGES),
           get_int(GL_MAX_DEBUG_GROUP_STACK_DEPTH), get_int(GL_MAX_LABEL_LENGTH));
    print_counts("initial");
    glGetPointerv(GL_DEBUG_CALLBACK_FUNCTION, &p);
    printf("callback NULL %d\n", p == NULL);
    p = &token;
    glGetPointerv(GL_DEBUG_CALLBACK_USER_PARAM, &p);
    printf("user param NULL %d\n", p == NULL);
    ct_check("initial queries");

    /* Off: inserted messages and errors are not logged, but the arguments are
     * still checked. */
    app(1, GL_DEBUG_SEVERITY_HIGH, "while off");
    glEnable(0x1234);
    ct_check("glEnable(0x1234) while off");
    insert(GL_DEBUG_SOURCE_API, GL_DEBUG_TYPE_OTHER, 1, GL_DEBUG_SEVERITY_HIGH, "bad source");
    ct_check("insert source API while off");
    print_counts("while off");

    glEnable(GL_DEBUG_OUTPUT);
    ct_check("glEnable(GL_DEBUG_OUTPUT)");
    glGetBooleanv(GL_DEBUG_OUTPUT, &b);
    glGetFloatv(GL_DEBUG_OUTPUT, &f);
    printf("enabled %d, boolean %d, integer %d, float %g\n", glIsEnabled(GL_DEBUG_OUTPUT), b,
           get_int(GL_DEBUG_OUTPUT), f);

    /* Inserted messages; LOW is off at first. */
    insert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_MARKER, 42, GL_DEBUG_SEVERITY_HIGH, "hello");
    glDebugMessageInsert(GL_DEBUG_SOURCE_THIRD_PARTY, GL_DEBUG_TYPE_PERFORMANCE, 7,
                         GL_DEBUG_SEVERITY_MEDIUM, 3, "abcdef");
    insert(GL_DEBUG_SOURCE_THIRD_PARTY, GL_DEBUG_TYPE_OTHER, 8, GL_DEBUG_SEVERITY_LOW, "low");
    glDebugMessageInsert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_PORTABILITY, 9,
                         GL_DEBUG_SEVERITY_NOTIFICATION, 0, "ignored");
    glDebugMessageInsert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR, 10,
                         GL_DEBUG_SEVERITY_HIGH, 5, "ab\0cd");
    ct_check("inserts");
    print_counts("after inserts");
    n = glGetDebugMessageLog(1, 5, sources, types, ids, severities, lengths, text);
    printf("fetch with a 5-byte buffer: %u\n", n);
    print_counts("after it");
    n = glGetDebugMessageLog(2, sizeof text, sources, types, ids, severities, lengths, text);
    printf("fetch 2: %u\n", n);
    print_message("first", sources[0], types[0], ids[0], severities[0], lengths[0], text);
    print_message("second", sources[1], types[1], ids[1], severities[1], lengths[1],
                  text + lengths[0]);
    n = glGetDebugMessageLog(8, sizeof text, sources, types, ids, severities, lengths, text);
    printf("fetch the rest: %u, lengths %d %d, bytes %d %d %d %d %d %d\n", n, lengths[0],
           lengths[1], text[1], text[2], text[3], text[4], text[5], text[6]);
    ct_check("fetches");

    /* Errors become messages. */
    glEnable(0x1234);
    ct_check("glEnable(0x1234)");
    glViewport(0, 0, -1, -1);
    ct_check("glViewport(-1, -1)");
    glPopMatrix();
    ct_check("glPopMatrix()");
    print_logged("after errors");
    text_prefix = 1;
    drain("error");
    text_prefix = 0;

    /* The log keeps the first 10. */
    for (i = 0; i < 12; i++) {
        sprintf(text, "message %u", i);
        app(100 + i, GL_DEBUG_SEVERITY_MEDIUM, text);
    }
    print_counts("after 12 inserts");
    n = glGetDebugMessageLog(3, 0, sources, types, ids, severities, lengths, NULL);
    printf("fetch 3 without a buffer: %u, ids %u %u %u, lengths %d %d %d\n", n, ids[0], ids[1],
           ids[2], lengths[0], lengths[1], lengths[2]);
    n = glGetDebugMessageLog(2, -1, NULL, NULL, NULL, NULL, NULL, NULL);
    printf("fetch 2 with bufSize -1 and no buffer: %u\n", n);
    ct_check("that");
    n = glGetDebugMessageLog(2, -1, sources, types, ids, severities, lengths, text);
    printf("fetch with bufSize -1: %u\n", n);
    ct_check("that");
    n = glGetDebugMessageLog(0xFFFFFFFFu, 0, NULL, NULL, NULL, NULL, NULL, NULL);
    printf("fetch all without arrays: %u\n", n);
    print_counts("emptied");
    drain("left");
    n = glGetDebugMessageLog(4, sizeof text, sources, types, ids, severities, lengths, text);
    printf("fetch from an empty log: %u\n", n);

    /* Message lengths. */
    memset(big, 'm', sizeof big);
    big[4095] = 0;
    insert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 1, GL_DEBUG_SEVERITY_HIGH, big);
    ct_check("insert 4095 characters");
    print_counts("then");
    glGetDebugMessageLog(1, 0, NULL, NULL, NULL, NULL, NULL, NULL);
    big[4095] = 'm';
    big[4096] = 0;
    insert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 2, GL_DEBUG_SEVERITY_HIGH, big);
    ct_check("insert 4096 characters");
    glDebugMessageInsert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 3,
                         GL_DEBUG_SEVERITY_HIGH, 4096, big);
    ct_check("insert length 4096");
    glDebugMessageInsert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 4,
                         GL_DEBUG_SEVERITY_HIGH, 4095, big);
    ct_check("insert length 4095");
    glDebugMessageInsert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 5,
                         GL_DEBUG_SEVERITY_HIGH, -100, "negative length");
    ct_check("insert length -100");
    insert(GL_DEBUG_SOURCE_WINDOW_SYSTEM, GL_DEBUG_TYPE_OTHER, 1, GL_DEBUG_SEVERITY_HIGH, "x");
    ct_check("insert source WINDOW_SYSTEM");
    insert(GL_DEBUG_SOURCE_APPLICATION, GL_DONT_CARE, 1, GL_DEBUG_SEVERITY_HIGH, "x");
    ct_check("insert type DONT_CARE");
    insert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 1, GL_DONT_CARE, "x");
    ct_check("insert severity DONT_CARE");
    insert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 1, 0x1234, "x");
    ct_check("insert severity 0x1234");
    print_logged("after bad inserts");
    n = glGetDebugMessageLog(16, sizeof text, sources, types, ids, severities, lengths, NULL);
    printf("fetched %u:", n);
    for (i = 0; i < n; i++)
        printf(" %s/%s/%d", debug_name(types[i]), debug_name(sources[i]),
               types[i] == GL_DEBUG_TYPE_ERROR ? -1 : lengths[i]);
    printf("\n");

    /* Control. */
    glDebugMessageControl(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, GL_DONT_CARE, 0,
                          NULL, GL_FALSE);
    ct_check("disable APPLICATION OTHER");
    app(1, GL_DEBUG_SEVERITY_HIGH, "disabled");
    insert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_MARKER, 2, GL_DEBUG_SEVERITY_HIGH, "marker");
    insert(GL_DEBUG_SOURCE_THIRD_PARTY, GL_DEBUG_TYPE_OTHER, 3, GL_DEBUG_SEVERITY_HIGH, "third");
    drain("after disabling APPLICATION OTHER");
    glDebugMessageControl(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, GL_DONT_CARE, 2,
                          control_ids, GL_TRUE);
    ct_check("enable IDs 5 and 6");
    app(5, GL_DEBUG_SEVERITY_LOW, "five low");
    app(6, GL_DEBUG_SEVERITY_HIGH, "six");
    app(7, GL_DEBUG_SEVERITY_HIGH, "seven");
    drain("by ID");
    glDebugMessageControl(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, GL_DEBUG_SEVERITY_HIGH,
                          0, NULL, GL_TRUE);
    app(5, GL_DEBUG_SEVERITY_MEDIUM, "five medium");
    app(7, GL_DEBUG_SEVERITY_HIGH, "seven high");
    app(7, GL_DEBUG_SEVERITY_MEDIUM, "seven medium");
    drain("HIGH on for all IDs");
    glDebugMessageControl(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, GL_DEBUG_SEVERITY_HIGH,
                          0, NULL, GL_FALSE);
    app(6, GL_DEBUG_SEVERITY_HIGH, "six high");
    app(6, GL_DEBUG_SEVERITY_MEDIUM, "six medium");
    drain("HIGH off for all IDs");
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DEBUG_SEVERITY_LOW, 0, NULL, GL_TRUE);
    insert(GL_DEBUG_SOURCE_THIRD_PARTY, GL_DEBUG_TYPE_MARKER, 4, GL_DEBUG_SEVERITY_LOW, "low on");
    drain("LOW on everywhere");
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DEBUG_SEVERITY_HIGH, 0, NULL, GL_FALSE);
    glEnable(0x1234);
    ct_check("glEnable(0x1234) with HIGH off");
    drain("HIGH off everywhere");
    glDebugMessageControl(GL_DEBUG_SOURCE_API, GL_DEBUG_TYPE_ERROR, GL_DONT_CARE, 0, NULL,
                          GL_TRUE);
    glEnable(0x1234);
    ct_check("glEnable(0x1234) with API ERROR on");
    drain("API ERROR on");
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, NULL, GL_TRUE);
    app(6, GL_DEBUG_SEVERITY_LOW, "all on");
    drain("all on");
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DEBUG_SEVERITY_LOW, 0, NULL, GL_FALSE);
    glDebugMessageControl(GL_DONT_CARE, GL_DEBUG_TYPE_OTHER, GL_DONT_CARE, 1, control_ids,
                          GL_FALSE);
    ct_check("IDs with source DONT_CARE");
    glDebugMessageControl(GL_DEBUG_SOURCE_APPLICATION, GL_DONT_CARE, GL_DONT_CARE, 1,
                          control_ids, GL_FALSE);
    ct_check("IDs with type DONT_CARE");
    glDebugMessageControl(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, GL_DEBUG_SEVERITY_LOW,
                          1, control_ids, GL_FALSE);
    ct_check("IDs with a severity");
    glDebugMessageControl(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, GL_DONT_CARE, -1,
                          control_ids, GL_FALSE);
    ct_check("count -1");
    glDebugMessageControl(0x1234, GL_DEBUG_TYPE_OTHER, GL_DONT_CARE, -1, control_ids, GL_FALSE);
    ct_check("count -1 and source 0x1234");
    glDebugMessageControl(0x1234, GL_DEBUG_TYPE_OTHER, GL_DONT_CARE, 0, NULL, GL_FALSE);
    ct_check("source 0x1234");
    glDebugMessageControl(GL_DEBUG_SOURCE_API, 0x1234, GL_DONT_CARE, 0, NULL, GL_FALSE);
    ct_check("type 0x1234");
    glDebugMessageControl(GL_DEBUG_SOURCE_API, GL_DEBUG_TYPE_OTHER, 0x1234, 0, NULL, GL_FALSE);
    ct_check("severity 0x1234");
    glDebugMessageControl(0x1234, GL_DONT_CARE, GL_DEBUG_SEVERITY_LOW, 2, control_ids, GL_FALSE);
    ct_check("source 0x1234 with IDs and a severity");
    /* A huge count in a call that fails: the IDs are not read. */
    glDebugMessageControl(GL_DONT_CARE, GL_DEBUG_TYPE_OTHER, GL_DONT_CARE, 0x7FFFFFFF,
                          control_ids, GL_FALSE);
    ct_check("count 0x7FFFFFFF with source DONT_CARE");
    glDebugMessageControl(GL_DEBUG_SOURCE_APPLICATION, 0x1234, GL_DONT_CARE, 0x7FFFFFFF,
                          control_ids, GL_FALSE);
    ct_check("count 0x7FFFFFFF with type 0x1234");
    drain("control errors");

    /* Groups. */
    glPushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 7, -1, "group one");
    ct_check("push");
    print_counts("in group one");
    glDebugMessageControl(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, GL_DONT_CARE, 1,
                          control_ids, GL_FALSE);
    app(5, GL_DEBUG_SEVERITY_HIGH, "five in group");
    app(6, GL_DEBUG_SEVERITY_HIGH, "six in group");
    glPushDebugGroup(GL_DEBUG_SOURCE_THIRD_PARTY, 8, 3, "twoXXX");
    app(5, GL_DEBUG_SEVERITY_HIGH, "five in group two");
    glDebugMessageControl(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_POP_GROUP, GL_DONT_CARE, 0,
                          NULL, GL_FALSE);
    glPopDebugGroup();
    print_counts("popped two");
    glPopDebugGroup();
    ct_check("pops");
    app(5, GL_DEBUG_SEVERITY_HIGH, "five after the group");
    print_counts("after the groups");
    drain("groups");
    glPushDebugGroup(GL_DEBUG_SOURCE_API, 1, -1, "api");
    ct_check("push source API");
    glPushDebugGroup(GL_DONT_CARE, 1, -1, "dont care");
    ct_check("push source DONT_CARE");
    glPushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 1, 4096, big);
    ct_check("push length 4096");
    glPushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 1, -1, big);
    ct_check("push 4096 characters");
    glPopDebugGroup();
    ct_check("pop the default group");
    drain("group errors");
    glDisable(GL_DEBUG_OUTPUT);
    for (i = 0; i < 70; i++)
        glPushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, i, -1, "deep");
    ct_errors("70 pushes");
    print_counts("full stack");
    for (i = 0; i < 70; i++)
        glPopDebugGroup();
    ct_errors("70 pops");
    print_counts("empty stack");
    glEnable(GL_DEBUG_OUTPUT);
    for (i = 0; i < 64; i++)
        glPushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, i, -1, "deep");
    ct_errors("64 pushes with output on");
    for (i = 0; i < 64; i++)
        glPopDebugGroup();
    ct_errors("64 pops with output on");
    drain("deep");

    /* The callback. */
    glDebugMessageCallback(on_message, &token);
    ct_check("glDebugMessageCallback");
    text_prefix = 1;
    glGetPointerv(GL_DEBUG_CALLBACK_FUNCTION, &p);
    printf("callback given back %d\n", p == (GLvoid *)on_message);
    glGetPointerv(GL_DEBUG_CALLBACK_USER_PARAM, &p);
    printf("user param given back %d\n", p == (GLvoid *)&token);
    glEnable(0x1234);
    printf("calls after glEnable(0x1234): %d, glGetError in the callback 0x%04X\n", calls,
           error_in_callback);
    ct_check("glEnable(0x1234) with a callback");
    glDebugMessageInsert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_MARKER, 77,
                         GL_DEBUG_SEVERITY_NOTIFICATION, 4, "markXXXX");
    printf("calls after an insert: %d\n", calls);
    glPushDebugGroup(GL_DEBUG_SOURCE_THIRD_PARTY, 3, -1, "called");
    printf("depth seen by the callback %d\n", depth_in_callback);
    /* An error the callback causes comes before the one its message reports. */
    nest = 1;
    glEnable(0x1234);
    printf("calls %d\n", calls);
    ct_check("glEnable(0x1234) whose callback calls glViewport(0, 0, -1, -1)");
    glPopDebugGroup();
    printf("depth seen by the callback %d\n", depth_in_callback);
    text_prefix = 0;
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    printf("synchronous %d\n", glIsEnabled(GL_DEBUG_OUTPUT_SYNCHRONOUS));
    app(1, GL_DEBUG_SEVERITY_HIGH, "synchronous");
    printf("calls %d, bad user param %d\n", calls, bad_user);
    print_counts("with a callback");
    glDisable(GL_DEBUG_OUTPUT);
    app(1, GL_DEBUG_SEVERITY_HIGH, "off");
    glEnable(0x1234);
    ct_check("glEnable(0x1234) with output off");
    printf("calls with output off: %d\n", calls);
    glEnable(GL_DEBUG_OUTPUT);
    glDebugMessageCallback(NULL, NULL);
    app(2, GL_DEBUG_SEVERITY_HIGH, "logged again");
    drain("callback removed");
    /* GL_ARB_debug_output's names, through OSMesaGetProcAddress. */
    {
        typedef void(APIENTRY * insert_fn)(GLenum, GLenum, GLuint, GLenum, GLsizei,
                                           const char *);
        typedef GLuint(APIENTRY * log_fn)(GLuint, GLsizei, GLenum *, GLenum *, GLuint *,
                                          GLenum *, GLsizei *, char *);
        insert_fn insert_arb = (insert_fn)OSMesaGetProcAddress("glDebugMessageInsertARB");
        log_fn log_arb = (log_fn)OSMesaGetProcAddress("glGetDebugMessageLogARB");
        printf("ARB names found: %d %d\n", insert_arb != NULL, log_arb != NULL);
        if (insert_arb && log_arb) {
            insert_arb(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 12,
                       GL_DEBUG_SEVERITY_HIGH, -1, "through ARB");
            n = log_arb(1, sizeof text, sources, types, ids, severities, lengths, text);
            printf("ARB log: %u", n);
            if (n == 1)
                print_message("", sources[0], types[0], ids[0], severities[0], lengths[0], text);
            else
                printf("\n");
        }
    }
    glDisable(GL_DEBUG_OUTPUT_SYNCHRONOUS);

    /* glBegin/glEnd, display lists, glPushAttrib. */
    glBegin(GL_POINTS);
    app(3, GL_DEBUG_SEVERITY_HIGH, "inside begin");
    glPushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 4, -1, "inside begin");
    glEnd();
    ct_check("KHR_debug calls between glBegin and glEnd");
    print_logged("after glBegin");
    drain("begin/end");
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glDisable(GL_DEBUG_OUTPUT);
    app(4, GL_DEBUG_SEVERITY_HIGH, "while compiling");
    glPushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 5, -1, "while compiling");
    glEndList();
    printf("after compiling: enabled %d\n", glIsEnabled(GL_DEBUG_OUTPUT));
    print_counts("after compiling");
    glPopDebugGroup();
    drain("compiling");
    glCallList(list);
    printf("after glCallList: enabled %d\n", glIsEnabled(GL_DEBUG_OUTPUT));
    glEnable(GL_DEBUG_OUTPUT);
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    glDisable(GL_DEBUG_OUTPUT);
    glPopAttrib();
    printf("after glPopAttrib: enabled %d\n", glIsEnabled(GL_DEBUG_OUTPUT));
    glEnable(GL_DEBUG_OUTPUT);
    ct_check("lists and attributes");

    labels();
    drain("label errors");

    glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ct_finish(&win, out);
    return 0;
}
