/*
** test_scene.c: the scene loader, both dialects: what it reads (defaults
** included) and every kind of file it refuses, with the exact message.
*/
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "ff_scene.h"
#include "testutil.h"

static char dir[64];

/* Scenes are loaded from dir/s.xml, next to a model m.3d and a texture t.png. */
static int setup(void **state)
{
    (void)state;
    tu_tmpdir(dir, sizeof dir);
    char cmd[512];
    snprintf(cmd, sizeof cmd, "%s sphere 1 8 8 %s/m.3d && cp textures/checker.png %s/t.png",
             tu_build("generator"), dir, dir);
    return system(cmd) == 0 ? 0 : -1;
}

static int teardown(void **state)
{
    (void)state;
    tu_rmdir(dir);
    return 0;
}

static int load(const char *xml, ff_scene *s, ff_error *err)
{
    char path[128];
    snprintf(path, sizeof path, "%s/s.xml", dir);
    return ff_scene_load_buffer(s, xml, strlen(xml), path, NULL, err);
}

static void test_world_defaults(void **state)
{
    (void)state;
    ff_scene s;
    ff_error err;
    const char *xml =
        "<world><camera><position x='1' y='2' z='3'/><lookAt x='0' y='0' z='0'/></camera>"
        "<group><models><model file='m.3d'/></models></group></world>";
    if (load(xml, &s, &err)) fail_msg("%s", err.msg);
    assert_int_equal(s.dialect, FF_DIALECT_WORLD);
    assert_true(s.has_camera);
    /* up (0,1,0), fov 60, near 1, far 1000 */
    assert_true(s.camera.up[1] == 1 && s.camera.fov == 60 && s.camera.znear == 1 && s.camera.zfar == 1000);
    assert_int_equal(s.width, 0);
    assert_int_equal(s.root.child_count, 1);
    const ff_model *m = &s.root.children[0].models[0];
    /* The assignment's material defaults: diffuse 200/255, ambient 50/255. */
    assert_true(m->material.diffuse[0] == (float)(200.0 / 255.0));
    assert_true(m->material.ambient[2] == (float)(50.0 / 255.0));
    assert_true(m->material.specular[0] == 0 && m->material.shininess == 0);
    assert_int_equal(m->texture, -1);
    assert_int_equal(s.light_count, 0);
    assert_int_equal(s.warning_count, 0);
    ff_scene_free(&s);
}

static void test_world_everything(void **state)
{
    (void)state;
    ff_scene s;
    ff_error err;
    const char *xml =
        "<world><window width='320' height='200'/>"
        "<lights><light type='POINT' posX='1' posy='2' POSZ='3'/>"
        "<light type='directional' dirx='0' diry='1' dirz='0'/>"
        "<light type='spotlight' posx='0' posy='5' posz='0' dirx='0' diry='-1' dirz='0' cutoff='30'/></lights>"
        "<group><transform><translate x='1'/><rotate angle='45' y='1'/><scale x='2' y='2' z='2'/></transform>"
        "<models><model file='m.3d'><texture file='t.png'/><color><diffuse R='255' G='0' B='0'/>"
        "<shininess value='64'/></color></model><model file='m.3d'/></models>"
        "<group><transform><translate time='4' align='True'><point x='0' y='0' z='0'/><point x='1' y='0' z='0'/>"
        "<point x='1' y='0' z='1'/><point x='0' y='0' z='1'/></translate><rotate time='2' x='0' y='1' z='0'/>"
        "</transform></group></group></world>";
    if (load(xml, &s, &err)) fail_msg("%s", err.msg);
    assert_int_equal(s.width, 320);
    assert_int_equal(s.light_count, 3);
    assert_true(s.lights[0].kind == FF_LIGHT_POINT && s.lights[0].position[2] == 3);
    assert_true(s.lights[2].kind == FF_LIGHT_SPOT && s.lights[2].cutoff == 30);
    const ff_group *g = &s.root.children[0];
    assert_int_equal(g->transform_count, 3);
    assert_int_equal(g->transforms[0].kind, FF_XF_TRANSLATE);
    assert_true(g->transforms[1].v[0] == 45 && g->transforms[1].v[2] == 1);
    /* One model file and one texture, loaded once though used twice. */
    assert_int_equal(s.mesh_count, 1);
    assert_int_equal(s.texture_count, 1);
    assert_true(g->models[0].material.diffuse[0] == 1 && g->models[0].material.diffuse[1] == 0);
    /* A colour group given replaces that group only: ambient stays default. */
    assert_true(g->models[0].material.ambient[0] == (float)(50.0 / 255.0));
    const ff_group *c = &g->children[0];
    assert_int_equal(c->transforms[0].kind, FF_XF_CURVE);
    assert_true(c->transforms[0].align && c->transforms[0].point_count == 4);
    assert_int_equal(c->transforms[1].kind, FF_XF_TIMED_ROTATE);
    /* The texture is flipped: the file's first row is the top (t = 1). */
    assert_int_equal(s.textures[0].width, 64);
    ff_scene_free(&s);
}

static void test_scene_dialect(void **state)
{
    (void)state;
    ff_scene s;
    ff_error err;
    const char *xml =
        "<scene><lights><light type='POINT' posX='0' posY='5' posZ='0' diffR='0.5'/></lights>"
        "<model file='m.3d'/>"
        "<group nome='x'><translate X='1' Z='2'/><rotate angle='90' axisZ='1'/><scale Y='3'/>"
        "<color R='0.5' G='1' B='0'/>"
        "<models><model file='m.3d' texture='t.png' diffR='1' ambiR='0.5' emisB='1' shine='10'/></models>"
        "<lights><light type='directional' dirX='1'/></lights></group></scene>";
    if (load(xml, &s, &err)) fail_msg("%s", err.msg);
    assert_int_equal(s.dialect, FF_DIALECT_SCENE);
    assert_false(s.has_camera);
    /* Phase-1 style: a model straight under <scene>, GL's defaults. */
    assert_int_equal(s.root.model_count, 1);
    assert_true(s.root.models[0].material.diffuse[0] == 0.8f && s.root.models[0].material.ambient[0] == 0.2f);
    /* A light colour group given replaces the group: G and B are 0. */
    assert_true(s.lights[0].diffuse[0] == 0.5f && s.lights[0].diffuse[1] == 0);
    const ff_group *g = &s.root.children[0];
    assert_string_equal(g->name, "x");
    assert_true(g->transforms[0].v[0] == 1 && g->transforms[0].v[1] == 0 && g->transforms[0].v[2] == 2);
    /* Missing scale components are 1. */
    assert_true(g->transforms[2].v[0] == 1 && g->transforms[2].v[1] == 3);
    assert_true(g->has_color && g->color[0] == 0.5f);
    const ff_material_desc *m = &g->models[0].material;
    assert_true(m->diffuse[0] == 1 && m->diffuse[1] == 0 && m->ambient[0] == 0.5f && m->emission[2] == 1);
    assert_true(m->shininess == 10);
    assert_int_equal(g->light_count, 1);
    ff_scene_free(&s);
}

static void test_warnings(void **state)
{
    (void)state;
    ff_scene s;
    ff_error err;
    const char *xml = "<world><group colour='red'><models><model file='m.3d'/></models></group></world>";
    if (load(xml, &s, &err)) fail_msg("%s", err.msg);
    assert_int_equal(s.warning_count, 1);
    char expect[256];
    snprintf(expect, sizeof expect, "%s/s.xml:1: <group>: unknown attribute 'colour' ignored", dir);
    assert_string_equal(s.warnings[0], expect);
    ff_scene_free(&s);

    /* Degenerate cameras are drawn as GL would (nothing), with a warning. */
    static const char *cameras[][2] = {
        { "<world><camera><position x='1' y='2' z='3'/><lookAt x='1' y='2' z='3'/></camera></world>",
          "the camera's position and lookAt are the same point: no view direction" },
        { "<world><camera><position x='0' y='5' z='0'/><lookAt x='0' y='0' z='0'/></camera></world>",
          "the camera's up vector is zero or along its view direction" },
        { "<world><camera><position x='0' y='0' z='5'/><lookAt x='0' y='0' z='0'/>"
          "<up x='0' y='0' z='0'/></camera></world>",
          "the camera's up vector is zero or along its view direction" },
    };
    for (size_t i = 0; i < sizeof cameras / sizeof cameras[0]; i++) {
        if (load(cameras[i][0], &s, &err)) fail_msg("%s", err.msg);
        /* The camera's warning, then that the scene draws nothing. */
        assert_int_equal(s.warning_count, 2);
        snprintf(expect, sizeof expect, "%s/s.xml:1: <camera>: %s", dir, cameras[i][1]);
        assert_string_equal(s.warnings[0], expect);
        snprintf(expect, sizeof expect, "%s/s.xml:1: <world>: the scene has no <model>: the frame is "
                 "only the background", dir);
        assert_string_equal(s.warnings[1], expect);
        ff_scene_free(&s);
    }

    /* The likely mistakes, each a warning with its line. */
    static const char *mistakes[][2] = {
        { "<world><group><transform><rotate x='0' y='1' z='0'/></transform><models><model "
          "file='m.3d'/></models></group></world>",
          "<rotate>: a <rotate> with neither 'angle' nor 'time' turns by 0 degrees" },
        { "<world><group><models><model file='m.3d'><color><diffuse R='0.8' G='0.2' B='0.2'/>"
          "</color></model></models></group></world>",
          "<diffuse>: R, G and B are 0 to 255 in <world> files; 0.8 0.2 0.2 reads as almost black "
          "(a colour written 0 to 1?)" },
        { "<world><group><models><model file='m.3d'><color><diffuse R='300' G='0' B='0'/>"
          "</color></model></models></group></world>",
          "<diffuse>: R=\"300\" is outside 0 to 255 (GL clamps it)" },
        { "<world><group><transform><rotate angel='30' y='1'/></transform><models><model "
          "file='m.3d'/></models></group></world>",
          "<rotate>: unknown attribute 'angel' ignored; did you mean 'angle'?" },
    };
    for (size_t i = 0; i < sizeof mistakes / sizeof mistakes[0]; i++) {
        if (load(mistakes[i][0], &s, &err)) fail_msg("%s", err.msg);
        assert_true(s.warning_count >= 1);
        snprintf(expect, sizeof expect, "%s/s.xml:1: %s", dir, mistakes[i][1]);
        assert_string_equal(s.warnings[0], expect);
        ff_scene_free(&s);
    }
}

/* Two transforms of one kind in a group: GL's meaning, each in document
** order, with a note that the assignment asks for one of each. */
static void test_transforms_in_order(void **state)
{
    (void)state;
    ff_scene s;
    ff_error err;
    char expect[512];
    const char *world = "<world><group><transform><translate x='1'/><rotate angle='90' y='1'/>"
                        "<translate x='2'/></transform><models><model file='m.3d'/></models>"
                        "</group></world>";
    if (load(world, &s, &err)) fail_msg("%s", err.msg);
    const ff_group *g = &s.root.children[0];
    assert_int_equal(g->transform_count, 3);
    assert_true(g->transforms[0].kind == FF_XF_TRANSLATE && g->transforms[0].v[0] == 1);
    assert_true(g->transforms[1].kind == FF_XF_ROTATE);
    assert_true(g->transforms[2].kind == FF_XF_TRANSLATE && g->transforms[2].v[0] == 2);
    assert_int_equal(s.warning_count, 1);
    snprintf(expect, sizeof expect, "%s/s.xml:1: <translate>: a second <translate> in one group; "
             "applied in document order (the assignment asks for one transform of each kind)", dir);
    assert_string_equal(s.warnings[0], expect);
    ff_scene_free(&s);
    const char *scene = "<scene><group><rotate angle='1' axisY='1'/><rotate angle='2' axisY='1'/>"
                        "<model file='m.3d'/></group></scene>";
    if (load(scene, &s, &err)) fail_msg("%s", err.msg);
    assert_int_equal(s.root.children[0].transform_count, 2);
    assert_int_equal(s.warning_count, 1);
    ff_scene_free(&s);
}

typedef struct bad_case {
    const char *xml;
    const char *message;        /* after "DIR/s.xml:" */
} bad_case;

static void test_rejections(void **state)
{
    (void)state;
    static const bad_case cases[] = {
        { "<scenery/>", "1: <scenery>: the root element must be <world> or <scene>" },
        { "<world><group><transfrom/></group></world>", "1: <transfrom>: unexpected element inside <group>; did you mean <transform>?" },
        { "<world><group><models><model file='m.3d'/></models></group><camera/></world>",
          "1: <camera>: missing <position>" },
        { "<world><group><transform><rotate angle='x' y='1'/></transform></group></world>",
          "1: <rotate>: attribute 'angle' is not a number: 'x'" },
        { "<world><group><transform><rotate angle='1e999' y='1'/></transform></group></world>",
          "1: <rotate>: attribute 'angle' is not a finite number: '1e999'" },
        { "<world><group><transform><scale x='nan'/></transform></group></world>",
          "1: <scale>: attribute 'x' is not a finite number: 'nan'" },
        { "<world><group><transform><rotate angle='30'/></transform></group></world>",
          "1: <rotate>: the rotation axis is zero" },
        { "<world><group><transform><rotate time='0' y='1'/></transform></group></world>",
          "1: <rotate>: attribute 'time' must be positive, got 0" },
        { "<world><group><transform><translate time='-2'><point/><point/><point/><point/></translate>"
          "</transform></group></world>", "1: <translate>: attribute 'time' must be positive, got -2" },
        { "<world><group><transform><translate time='2'><point/><point/><point/></translate>"
          "</transform></group></world>", "1: <translate>: a timed translate needs at least 4 points, got 3" },
        { "<world><group><transform><translate time='2' align='maybe'><point/></translate>"
          "</transform></group></world>", "1: <translate>: attribute 'align' must be true or false, got 'maybe'" },
        { "<world><group><models><model file='nope.3d'/></models></group></world>",
          "1: <model>: model file 'nope.3d' not found (looked in 'DIR' and '.')" },
        { "<world><group><models><model file='m.3d'><texture file='nope.png'/></model></models></group></world>",
          "1: <texture>: texture file 'nope.png' not found (looked in 'DIR' and '.')" },
        { "<world><group><models><model/></models></group></world>", "1: <model>: missing attribute 'file'" },
        { "<world><lights><light type='laser'/></lights></world>",
          "1: <light>: unknown light type 'laser' (point, directional or spot)" },
        { "<world><lights><light type='point' posx='1' posy='1'/></lights></world>",
          "1: <light>: missing attribute 'posz'" },
        { "<world><lights><light type='spot' posx='0' posy='0' posz='0' dirx='0' diry='-1' dirz='0' "
          "cutoff='120'/></lights></world>", "1: <light>: cutoff must be from 0 to 90 degrees, got 120" },
        { "<world><lights><light type='point' posx='0' posy='0' posz='0'/><light type='point' posx='0' posy='0' posz='0'/>"
          "<light type='point' posx='0' posy='0' posz='0'/><light type='point' posx='0' posy='0' posz='0'/>"
          "<light type='point' posx='0' posy='0' posz='0'/><light type='point' posx='0' posy='0' posz='0'/>"
          "<light type='point' posx='0' posy='0' posz='0'/><light type='point' posx='0' posy='0' posz='0'/>\n"
          "<light type='point' posx='0' posy='0' posz='0'/></lights></world>",
          "2: <light>: more than 8 lights (GL_LIGHT0 to GL_LIGHT7)" },
        { "<world><window width='0' height='10'/></world>",
          "1: <window>: window size 0x10 is not whole numbers from 1 to 16384" },
        { "<world><camera><position x='0' y='0' z='5'/><lookAt x='0' y='0' z='0'/>"
          "<projection near='10' far='1'/></camera></world>",
          "1: <projection>: need 0 < near < far, got near 10, far 1" },
        { "<world><group><models><model file='m.3d'><color><shininess value='200'/></color></model>"
          "</models></group></world>", "1: <shininess>: shininess must be from 0 to 128, got 200" },
        { "<world><group>", "1:15: not well-formed XML: Premature end of data in tag group line 1 (--lenient tries to recover)" },
        /* The first error, not the last: the unclosed <model> on line 2. */
        { "<world><group><models>\n<model file='m.3d'>\n</models></group>\n\n</world>",
          "3:10: not well-formed XML: <model> (line 2) is not closed before </models> (--lenient tries to recover)" },
        /* libxml2 reports this one through its generic error function. */
        { "<?xml version='1.0' encoding='SHIFT_JIS'?>\n<world>\xff\xfe</world>",
          "2: cannot read the XML: input conversion failed due to input error, bytes 0xFF 0xFE 0x3C 0x2F" },
        { "<!DOCTYPE world [<!ENTITY a 'b'>]><world/>", "1: a DOCTYPE declaration is not allowed in a scene file" },
        { "<scene><group><translate X='1'><point X='1'/></translate></group></scene>",
          "1: <point>: points need a 'time' on their <translate>" },
        { "<scene><lights><light type='DIRECTIONAL'/></lights></scene>",
          "1: <light>: the light's direction is zero (dirX, dirY, dirZ)" },
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        ff_scene s;
        ff_error err = { "" };
        char expect[2200], msg[1024];
        snprintf(msg, sizeof msg, "%s", cases[i].message);
        /* DIR stands for the test folder. */
        char *d = strstr(msg, "DIR");
        if (d) {
            char tail[1024];
            snprintf(tail, sizeof tail, "%s", d + 3);
            snprintf(d, sizeof msg - (size_t)(d - msg), "%s%s", dir, tail);
        }
        if (strncmp(msg, "a DOCTYPE", 9) == 0) snprintf(expect, sizeof expect, "%s/s.xml: %s", dir, msg);
        else snprintf(expect, sizeof expect, "%s/s.xml:%s", dir, msg);
        print_message("case %zu: %s\n", i, cases[i].message);
        assert_int_equal(load(cases[i].xml, &s, &err), -1);
        assert_string_equal(err.msg, expect);
    }
}

static void test_lenient(void **state)
{
    (void)state;
    ff_scene s;
    ff_error err;
    char path[128];
    snprintf(path, sizeof path, "%s/s.xml", dir);
    const char *xml = "<world> <>\n<group><transform><rotate angle=-90 x=\"1\" y=\"0\" z=\"0\" /></transform>"
                      "<models><model file=\"m.3d\"/></models></group></world>";
    assert_int_equal(ff_scene_load_buffer(&s, xml, strlen(xml), path, NULL, &err), -1);
    ff_load_options lo = { .lenient = 1 };
    if (ff_scene_load_buffer(&s, xml, strlen(xml), path, &lo, &err)) fail_msg("%s", err.msg);
    /* The unquoted angle was repaired, so the rotation keeps its axis. */
    const ff_transform *t = &s.root.children[0].transforms[0];
    assert_true(t->kind == FF_XF_ROTATE && t->v[0] == -90 && t->v[1] == 1);
    assert_true(s.warning_count >= 2);
    char expect[256];
    snprintf(expect, sizeof expect, "%s/s.xml: line 2: quoted an attribute value", dir);
    assert_string_equal(s.warnings[0], expect);
    ff_scene_free(&s);
}

static void test_search_folder(void **state)
{
    (void)state;
    /* A model found in the search folder when not beside the scene. */
    ff_scene s;
    ff_error err;
    const char *xml = "<world><group><models><model file='m.3d'/></models></group></world>";
    ff_load_options lo = { .search_dir = dir };
    assert_int_equal(ff_scene_load_buffer(&s, xml, strlen(xml), "/nonexistent/s.xml", &lo, &err), 0);
    assert_int_equal(s.mesh_count, 1);
    ff_scene_free(&s);
}

/* A file is read once however it is spelt, and what a scene may hold is
** bounded: the texels of its textures and the vertices of its models. */
static void test_files_and_budget(void **state)
{
    (void)state;
    ff_scene s;
    ff_error err;
    char path[128], expect[1024];
    snprintf(path, sizeof path, "%s/s.xml", dir);
    const char *xml = "<world><group><models>"
                      "<model file='m.3d'><texture file='t.png'/></model>"
                      "<model file='./m.3d'><texture file='./t.png'/></model>"
                      "<model file='.//m.3d'><texture file='././t.png'/></model>"
                      "</models></group></world>";
    assert_int_equal(ff_scene_load_buffer(&s, xml, strlen(xml), path, NULL, &err), 0);
    assert_int_equal(s.mesh_count, 1);
    assert_int_equal(s.texture_count, 1);
    const uint64_t texels = (uint64_t)s.textures[0].width * (uint64_t)s.textures[0].height;
    const uint64_t vertices = s.meshes[0].count;
    ff_scene_free(&s);
    /* One texel fewer than the texture has is too few; exactly enough passes. */
    ff_load_options lo = { .max_texels = texels - 1 };
    assert_int_equal(ff_scene_load_buffer(&s, xml, strlen(xml), path, &lo, &err), -1);
    snprintf(expect, sizeof expect, "%s/s.xml:1: <texture>: %s/t.png: the scene's textures would "
             "hold %llu texels, over the limit of %llu (--max-texels raises it)", dir, dir,
             (unsigned long long)texels, (unsigned long long)(texels - 1));
    assert_string_equal(err.msg, expect);
    lo.max_texels = texels;
    assert_int_equal(ff_scene_load_buffer(&s, xml, strlen(xml), path, &lo, &err), 0);
    ff_scene_free(&s);
    ff_load_options lv = { .max_vertices = vertices - 1 };
    assert_int_equal(ff_scene_load_buffer(&s, xml, strlen(xml), path, &lv, &err), -1);
    assert_non_null(strstr(err.msg, "over the limit of"));
    assert_non_null(strstr(err.msg, "(--max-vertices raises it)"));
    /* An absolute name, from a scene in the current folder: found as given
    ** (here a file that is no model, refused without its line repeated). */
    const char *abs_xml = "<world><group><models><model file='/etc/passwd'/></models></group></world>";
    assert_int_equal(ff_scene_load_buffer(&s, abs_xml, strlen(abs_xml), "s.xml", NULL, &err), -1);
    assert_string_equal(err.msg, "s.xml:1: <model>: /etc/passwd:1: does not start like a .3d model "
                                 "(its first line must be the vertex count, a whole number)");
    /* A name too long for a path is refused, not cut short to another file. */
    char longxml[6000];
    int n = snprintf(longxml, sizeof longxml, "<world><group><models><model file='");
    for (int i = 0; i < 4200; i++) longxml[n++] = i % 2 ? '/' : '.';
    snprintf(longxml + n, sizeof longxml - (size_t)n, "m.3d'/></models></group></world>");
    assert_int_equal(ff_scene_load_buffer(&s, longxml, strlen(longxml), path, NULL, &err), -1);
    assert_non_null(strstr(err.msg, "...': the name is too long for a path"));
}

/* --sandbox: nothing outside the scene's folder and the search folder. */
static void test_sandbox(void **state)
{
    (void)state;
    ff_scene s;
    ff_error err;
    char path[128], cmd[512], expect[1024];
    snprintf(path, sizeof path, "%s/s.xml", dir);
    snprintf(cmd, sizeof cmd, "mkdir -p %s/sub && ln -sf %s/m.3d %s/sub/inside.3d && "
             "ln -sf /etc/hostname %s/out.3d", dir, dir, dir, dir);
    assert_int_equal(system(cmd), 0);
    ff_load_options lo = { .sandbox = 1 };
    static const struct { const char *file, *message; } cases[] = {
        { "/etc/passwd", "model file '/etc/passwd': an absolute name is not read with --sandbox" },
        { "sub/../m.3d", "model file 'sub/../m.3d': '..' is not followed with --sandbox" },
        { "out.3d", "model file 'out.3d' leads out of the scene's folder (a symbolic link?); not "
                    "read with --sandbox" },
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        char xml[512];
        snprintf(xml, sizeof xml, "<world><group><models><model file='%s'/></models></group></world>",
                 cases[i].file);
        assert_int_equal(ff_scene_load_buffer(&s, xml, strlen(xml), path, &lo, &err), -1);
        snprintf(expect, sizeof expect, "%s/s.xml:1: <model>: %s", dir, cases[i].message);
        assert_string_equal(err.msg, expect);
    }
    /* A link that stays inside is read; so is the plain name. */
    const char *ok = "<world><group><models><model file='sub/inside.3d'/><model file='m.3d'/>"
                     "</models></group></world>";
    assert_int_equal(ff_scene_load_buffer(&s, ok, strlen(ok), path, &lo, &err), 0);
    assert_int_equal(s.mesh_count, 1);
    ff_scene_free(&s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_world_defaults),
        cmocka_unit_test(test_world_everything),
        cmocka_unit_test(test_scene_dialect),
        cmocka_unit_test(test_warnings),
        cmocka_unit_test(test_rejections),
        cmocka_unit_test(test_lenient),
        cmocka_unit_test(test_search_folder),
        cmocka_unit_test(test_files_and_budget),
        cmocka_unit_test(test_transforms_in_order),
        cmocka_unit_test(test_sandbox),
    };
    return cmocka_run_group_tests_name("scene", tests, setup, teardown);
}
