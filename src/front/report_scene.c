/*
 * report_scene.c — front: the warnings of a scene the command reads
 * without the door (commands.h), in this build's precision. It exists only
 * until every command reads its scene through the door (core/door.h);
 * it keeps no message of its own: rs_report_warning prints them.
 */
#include "commands.h"
#include "core/scene.h"

void rs_report_scene_warnings(const rs_scene *s)
{
    for (int i = 0; i < s->nwarnings && i < RS_SCENE_WARNINGS; i++)
        rs_report_warning(s->file, &s->warnings[i].e);
    rs_report_more_warnings(s->file, s->nwarnings - RS_SCENE_WARNINGS);
}
